#include <sstream>

#include <teleop/hw/ati/net_ft_sensor.hpp>

namespace teleop::hw::ati {

DeviceReport NetFtSensor::report() const {
  const NetFtStats& s = stats_;
  DeviceReport r;
  r.name = "ft";
  std::ostringstream j;
  j << "{\"driver\":\"ati\",\"records\":" << s.records << ",\"lost\":" << s.lost
    << ",\"duplicates\":" << s.duplicates << ",\"reordered\":" << s.reordered
    << ",\"stale\":" << s.stale << ",\"malformed\":" << s.malformed << ",\"resends\":" << s.resends
    << ",\"status_faults\":" << s.status_faults << ",\"restarts\":" << s.restarts << "}";
  r.json = j.str();
  std::ostringstream t;
  t << "  ft: " << s.records << " records, " << s.lost << " lost, " << s.duplicates
    << " duplicates, " << s.reordered << " reordered, " << s.stale << " stale, " << s.malformed
    << " malformed, " << s.resends << " start resends, " << s.status_faults
    << " with fault status, " << s.restarts << " sequence restarts taken up\n";
  r.text = t.str();
  return r;
}

}  // namespace teleop::hw::ati
