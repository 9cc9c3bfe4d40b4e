#pragma once
// The calibration file: a partial teleopd config of this rig's own values (calibration.* and
// transmission.offset_rad / ratio), layered after the shipped config (--config A --config B).

#include <string>
#include <vector>

#include <teleop/app/config/config.hpp>

namespace teleop::calibrate {

/// The file's text for config's calibration and transmission sections.
[[nodiscard]] std::string calibration_yaml(const app::Config& config, const std::string& note);

/// Writes text to path (through a temporary beside it, so a half-written file never stays);
/// throws std::runtime_error naming the path.
void write_file(const std::string& path, const std::string& text);

/// Now in UTC, ISO 8601 to the second.
[[nodiscard]] std::string utc_now();

}  // namespace teleop::calibrate
