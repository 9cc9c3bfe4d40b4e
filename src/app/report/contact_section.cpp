#include <algorithm>
#include <cstdio>
#include <string>

#include <teleop/app/report/contact_section.hpp>
#include <teleop/app/report/json_writer.hpp>

namespace teleop::app {

namespace {
// The plunger's tip is the tool's own position while they touch (the same double); a gap
// above this is the tool having left it, not rounding.
constexpr double kTouching_m = 1e-9;
}  // namespace

EncoderContact::EncoderContact(const Eigen::Vector3d& axis) noexcept
    : axis_(axis.norm() > 0.0 ? axis.normalized() : axis) {}

void EncoderContact::add(double time_s, const Eigen::Vector3d& base_p_tool_m,
                         const Eigen::Vector3d& base_p_plunger_m, bool following) noexcept {
  if (!following || !base_p_tool_m.allFinite() || !base_p_plunger_m.allFinite()) {
    off_ = false;
    return;
  }
  ++samples_;
  const double past_m = axis_.dot(base_p_plunger_m - base_p_tool_m);
  if (past_m <= kTouching_m) {
    off_ = false;
    return;
  }
  ++off_samples_;
  furthest_past_m_ = std::max(furthest_past_m_, past_m);
  if (!off_) {
    off_ = true;
    off_since_s_ = time_s;
    ++stretches_;
  }
  longest_off_s_ = std::max(longest_off_s_, time_s - off_since_s_);
}

SummarySection contact_section(const EncoderContact& c) {
  const double share = c.samples() > 0
                           ? static_cast<double>(c.off_samples()) / static_cast<double>(c.samples())
                           : 0.0;
  JsonWriter w;
  w.begin_object();
  w.key("samples").value(c.samples());
  w.key("off_samples").value(c.off_samples());
  w.key("off_share").value(share);
  w.key("stretches").value(c.stretches());
  w.key("longest_off_s").value(c.longest_off_s());
  w.key("furthest_past_m").value(c.furthest_past_m());
  w.end_object();
  char text[200];
  std::snprintf(text, sizeof text,
                "  encoder contact: the tool past the plunger's end in %.1f %% of the samples, "
                "%llu times, at most %.3f s and %.3f mm\n",
                100.0 * share, static_cast<unsigned long long>(c.stretches()), c.longest_off_s(),
                1e3 * c.furthest_past_m());
  return SummarySection{"encoder_contact", w.str(), text};
}

}  // namespace teleop::app
