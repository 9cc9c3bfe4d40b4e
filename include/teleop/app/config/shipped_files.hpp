#pragma once
// The files teleop ships in its config folder (cyclonedds-loopback.xml, the example configs),
// found the same way whatever the working directory: beside the installed binary first
// (PREFIX/bin/teleopd → PREFIX/share/teleop/config/), else in the source tree the build came
// from. A default path (one no config file names) is resolved here, never against the working
// directory or a config file's folder.

#include <string>

namespace teleop::app {

/// The absolute path of the shipped config-folder file name (the installed one when it exists,
/// else the source tree's; the installed path when neither exists, for the error to name).
[[nodiscard]] std::string shipped_config(const std::string& name);

}  // namespace teleop::app
