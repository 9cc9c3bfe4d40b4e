#include "move_refusal_text.hpp"

#include <cstdio>

#include <teleop/app/report/json_writer.hpp>

namespace teleop::app::detail {

std::string refusal_text(const core::MoveCheck& check) {
  char buf[320];
  const int joint = check.joint + 1;
  switch (check.refusal) {
    case core::MoveRefusal::kNone:
      return "";
    case core::MoveRefusal::kTooFarFromHome:
      std::snprintf(buf, sizeof buf,
                    "joint %d is %.4g rad from home, more than controller.homing.max_distance_rad "
                    "= %.4g rad; jog it closer (teleopctl jog %d STEP) or move the arm by hand",
                    joint, check.value_rad, check.bound_rad, joint);
      return buf;
    case core::MoveRefusal::kJogTooLarge:
      std::snprintf(buf, sizeof buf,
                    "a step of %.4g rad for joint %d is more than controller.jog.max_step_rad = "
                    "%.4g rad",
                    check.value_rad, joint, check.bound_rad);
      return buf;
    case core::MoveRefusal::kOutsideLimits:
      std::snprintf(buf, sizeof buf,
                    "joint %d would go to %.4g rad, past its limit %.4g rad (the URDF's, less "
                    "safety.joint_limit_margin_rad)",
                    joint, check.value_rad, check.bound_rad);
      return buf;
    case core::MoveRefusal::kInvalid:
      return "no such joint (1 to 6), or the step or the measurement is not a finite number";
  }
  return "refused";
}

SummarySection first_motion_section(bool reduced_speed, const core::MoveCheck& autostart_refusal) {
  JsonWriter w;
  w.begin_object();
  w.key("reduced_speed").value(reduced_speed);
  std::string text = std::string("  reduced speed: ") + (reduced_speed ? "on" : "off") + "\n";
  w.key("autostart_refused");
  if (autostart_refusal.refusal == core::MoveRefusal::kNone) {
    w.null();
  } else {
    const std::string why = refusal_text(autostart_refusal);
    w.value(why);
    text += "  autostart refused: " + why + "\n";
  }
  w.end_object();
  return SummarySection{"first_motion", w.str(), text};
}

}  // namespace teleop::app::detail
