// The run summary's "master" section: what the external master sent and what became of it.
// Every datagram is either accepted or counted under one reason, so datagrams = accepted +
// rejected.

#include <cstdio>
#include <string>

#include <teleop/app/report/json_writer.hpp>
#include <teleop/app/runtime/master_input.hpp>
#include <teleop/io/udp/udp_master.hpp>

namespace teleop::app {
namespace {

struct Reason {
  const char* name;
  std::uint64_t count;
};

std::vector<Reason> reasons(const io::udp::UdpMasterCounts& c) {
  std::vector<Reason> r;
  for (std::size_t k = 1; k < io::udp::kDatagramRejectCount; ++k) {
    r.push_back({io::udp::name_of(static_cast<io::udp::DatagramReject>(k)), c.malformed[k]});
  }
  r.push_back({"replayed_sequence", c.replayed});
  for (std::size_t k = 1; k < core::kMasterRejectCount; ++k) {
    r.push_back({core::name_of(static_cast<core::MasterReject>(k)), c.check.rejected[k]});
  }
  return r;
}

SummarySection udp_section(const io::udp::UdpMaster& master) {
  const io::udp::UdpMasterCounts c = master.counts();
  const std::vector<Reason> rejected = reasons(c);
  std::uint64_t total = 0;
  JsonWriter w;
  w.begin_object();
  w.key("source").value("udp");
  w.key("address").value(master.address());
  w.key("port").value(static_cast<std::uint64_t>(master.port()));
  w.key("datagrams").value(c.datagrams);
  w.key("accepted").value(c.check.accepted);
  w.key("rejected_by_reason").begin_object();
  std::string listed;
  for (const Reason& r : rejected) {
    w.key(r.name).value(r.count);
    total += r.count;
    if (r.count > 0)
      listed += std::string(listed.empty() ? "" : ", ") + r.name + " " + std::to_string(r.count);
  }
  w.end_object();
  w.key("rejected").value(total);
  w.key("lost").value(c.lost);
  w.key("sessions").value(c.sessions);
  w.key("receive_errors").value(c.receive_errors);
  w.end_object();
  char text[160];
  std::snprintf(text, sizeof text,
                "  master: udp %s:%u, %llu datagrams, %llu accepted, %llu rejected, %llu lost",
                master.address().c_str(), static_cast<unsigned>(master.port()),
                static_cast<unsigned long long>(c.datagrams),
                static_cast<unsigned long long>(c.check.accepted),
                static_cast<unsigned long long>(total), static_cast<unsigned long long>(c.lost));
  return SummarySection{"master", w.str(),
                        std::string(text) + (listed.empty() ? "" : " (" + listed + ")") + "\n"};
}

}  // namespace

std::function<SummarySection()> master_report(const core::MasterSource& master) {
  if (const auto* udp = dynamic_cast<const io::udp::UdpMaster*>(&master)) {
    return [udp] { return udp_section(*udp); };
  }
  return {};
}

}  // namespace teleop::app
