// docs/faults.md's table, printed from core's fault list (test_fault_table.cpp keeps the
// document's table equal to it).
#include <teleop/app/runtime/fault.hpp>

namespace teleop::app {

std::string fault_table_markdown() {
  std::string out =
      "| fault | raised when | the daemon does | the operator does next | `controller_status` |\n"
      "|---|---|---|---|---|\n";
  for (const core::FaultInfo& f : core::kFaultTable) {
    const std::string code =
        f.status_code == core::kNoStatusCode ? "–" : std::to_string(f.status_code);
    out += std::string("| `") + f.name + "` | " + f.raised_when + " | " + f.daemon_does + " | " +
           f.operator_does + " | " + code + " |\n";
  }
  return out;
}

}  // namespace teleop::app
