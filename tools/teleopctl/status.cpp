#include "status.hpp"

#include <cstdio>
#include <string>
#include <unistd.h>

#include <teleop/io/dds/client/topic_echo.hpp>

namespace teleop::tools {
namespace {

// "label value unit" for a key the daemon sends; "" for one it does not (the master's counts
// come only with a DDS master), so the line never shows a label without its value.
std::string part(const io::dds::DiagnosticsSnapshot& s, const char* separator, const char* label,
                 const char* key, const char* unit = "") {
  const std::string v = s.value(key);
  return v.empty() ? std::string() : std::string(separator) + label + " " + v + unit;
}

std::string line(const io::dds::DiagnosticsSnapshot& s) {
  // The last fault's whole text (motor, bits, since when) where the daemon sends it.
  std::string faults = s.value("fault_count");
  std::string last = s.value("fault");
  if (last.empty()) last = s.value("last_fault");
  if (!last.empty()) faults += " (" + last + ")";
  return "state " + s.message + " | faults " + faults + " | tick " + s.value("tick_compute_us") +
         " us, overruns " + s.value("overruns") + " | master age " + s.value("master_age_s") +
         " s" + part(s, ", ", "rejected", "master_rejected") +
         part(s, " | ", "force", "force_N", " N") +
         part(s, " | ", "reduced speed", "reduced_speed");
}

}  // namespace

int run_status(io::dds::Participant& participant, bool once, std::chrono::milliseconds timeout,
               const std::atomic<bool>& stop) {
  io::dds::DiagnosticsReader reader(participant);
  const bool tty = ::isatty(STDOUT_FILENO) == 1;
  bool seen = false;
  while (!stop.load()) {
    const auto snapshot = reader.next(timeout);
    if (!snapshot) {
      if (!seen || once) {
        std::fprintf(stderr, "teleopctl: no daemon status on rt/diagnostics within %.3g s\n",
                     std::chrono::duration<double>(timeout).count());
        return kNoAnswer;
      }
      std::printf(tty ? "\r\033[K(no status for %.3g s)" : "(no status for %.3g s)\n",
                  std::chrono::duration<double>(timeout).count());
      std::fflush(stdout);
      continue;
    }
    seen = true;
    std::printf(tty && !once ? "\r\033[K%s" : "%s\n", line(*snapshot).c_str());
    std::fflush(stdout);
    if (once) return kExitAccepted;
  }
  if (tty) std::printf("\n");
  return kExitAccepted;
}

}  // namespace teleop::tools
