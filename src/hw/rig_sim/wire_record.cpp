#include <iomanip>

#include <teleop/hw/rig_sim/wire_record.hpp>

namespace teleop::hw::rigsim {

namespace {

const char* name(WireKind kind) {
  switch (kind) {
    case WireKind::kGoal:
      return "goal";
    case WireKind::kTorque:
      return "torque";
    case WireKind::kReboot:
      return "reboot";
  }
  return "unknown";
}

}  // namespace

void write_wire_csv(std::ostream& out, const std::vector<WireEvent>& events) {
  out << "time_s,packet,id,kind,raw,motor_rad,result\n" << std::setprecision(9);
  for (const WireEvent& e : events) {
    out << e.time_s << ',' << e.packet << ',' << static_cast<int>(e.id) << ',' << name(e.kind)
        << ',' << e.raw << ',' << e.motor_rad << ',' << static_cast<int>(e.result) << '\n';
  }
}

}  // namespace teleop::hw::rigsim
