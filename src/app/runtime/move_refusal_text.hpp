#pragma once
// The words of a refused move (homing too far, a jog too large or past a limit), for a command's
// reply and the run summary; joints are named from 1, as the operator gives them.

#include <string>

#include <teleop/app/report/run_summary.hpp>
#include <teleop/core/first_motion.hpp>

namespace teleop::app::detail {

/// "joint 2 is 0.84 rad from home, more than controller.homing.max_distance_rad = 0.5 rad; ..."
/// ("" for kNone).
[[nodiscard]] std::string refusal_text(const core::MoveCheck& check);

/// The summary's first_motion section: the reduced-speed mode at the end, and why the
/// autostart was refused (null: it was not).
[[nodiscard]] SummarySection first_motion_section(bool reduced_speed,
                                                  const core::MoveCheck& autostart_refusal);

}  // namespace teleop::app::detail
