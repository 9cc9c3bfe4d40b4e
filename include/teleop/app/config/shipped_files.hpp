#pragma once
// The files teleop ships in its config folder, as the daemon finds them: io::shipped_config's
// search (beside the installed binary, else the source tree), which teleopctl shares.

#include <string>

#include <teleop/io/shipped_files.hpp>

namespace teleop::app {

/// io::shipped_config(name).
[[nodiscard]] std::string shipped_config(const std::string& name);

}  // namespace teleop::app
