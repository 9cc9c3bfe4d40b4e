// The run summary's "master" section: what the external master sent and what became of it.
// Every datagram is either accepted or counted under one reason, so datagrams = accepted +
// rejected; what the kernel dropped never arrived and is counted beside them. What a sender or
// the network did that the operator should know of (a second sender, a clock that had to be
// re-based, datagrams dropped or refused for their age) is a warning line too.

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
  r.push_back({"other_session", c.other_session});
  r.push_back({"old_session", c.old_session});
  r.push_back({"replayed_sequence", c.replayed});
  r.push_back({"reordered", c.reordered});
  for (std::size_t k = 1; k < core::kMasterRejectCount; ++k) {
    r.push_back({core::name_of(static_cast<core::MasterReject>(k)), c.check.rejected[k]});
  }
  return r;
}

std::vector<std::string> warnings(const io::udp::UdpMasterCounts& c) {
  std::vector<std::string> w;
  const auto count = [](std::uint64_t n, const char* what) {
    std::string line = "master: ";
    line.append(std::to_string(n)).append(" ").append(what);
    return line;
  };
  if (c.other_session + c.old_session > 0) {
    w.push_back(count(c.other_session + c.old_session,
                      "datagrams of another sender session refused: two senders on one port?"));
  }
  if (c.clock_rebased > 0) {
    w.push_back(count(c.clock_rebased, "clock re-bases: the sender's stamps jumped ahead"));
  }
  const std::uint64_t aged =
      c.check.rejected[static_cast<std::size_t>(core::MasterReject::kStale)] +
      c.check.rejected[static_cast<std::size_t>(core::MasterReject::kFuture)];
  if (aged > 0) {
    w.push_back(count(aged,
                      "datagrams refused as stale or future: a late network or a clock "
                      "glitch (the arm holds while they are)"));
  }
  if (c.kernel_dropped > 0) {
    w.push_back(count(c.kernel_dropped, "datagrams dropped by the kernel, its buffer full"));
  }
  return w;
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
  w.key("clock_rebased").value(c.clock_rebased);
  w.key("kernel_dropped").value(c.kernel_dropped);
  w.key("receive_errors").value(c.receive_errors);
  const std::vector<std::string> warned = warnings(c);
  w.key("warnings").begin_array();
  std::string warning_lines;
  for (const std::string& line : warned) {
    w.value(line);
    warning_lines.append("  warning: ").append(line).append("\n");
  }
  w.end_array();
  w.end_object();
  char text[200];
  std::snprintf(text, sizeof text,
                "  master: udp %s:%u, %llu datagrams, %llu accepted, %llu rejected, %llu lost, "
                "%llu dropped by the kernel",
                master.address().c_str(), static_cast<unsigned>(master.port()),
                static_cast<unsigned long long>(c.datagrams),
                static_cast<unsigned long long>(c.check.accepted),
                static_cast<unsigned long long>(total), static_cast<unsigned long long>(c.lost),
                static_cast<unsigned long long>(c.kernel_dropped));
  return SummarySection{
      "master", w.str(),
      std::string(text) + (listed.empty() ? "" : " (" + listed + ")") + "\n" + warning_lines};
}

}  // namespace

std::function<SummarySection()> master_report(const core::MasterSource& master) {
  if (const auto* udp = dynamic_cast<const io::udp::UdpMaster*>(&master)) {
    return [udp] { return udp_section(*udp); };
  }
  return {};
}

}  // namespace teleop::app
