#pragma once
// The linear encoder's contact, part of the run summary ("encoder_contact"): how long and how far
// the tool was retracted past the end of the plunger's travel while following, counted off the
// loop thread from the telemetry's ground truth. The dental paper says its encoder was always in
// contact; where the plant's tool leaves the plunger, the encoder reads the plunger's end instead
// of the tool (docs/plant.md), and this section says so in numbers.

#include <cstdint>

#include <Eigen/Core>

#include <teleop/app/report/run_summary.hpp>

namespace teleop::app {

class EncoderContact {
 public:
  /// axis: the encoder's push direction n in base_link.
  explicit EncoderContact(const Eigen::Vector3d& axis) noexcept;

  /// One sample's tool and plunger positions [m], counted only while following.
  void add(double time_s, const Eigen::Vector3d& base_p_tool_m,
           const Eigen::Vector3d& base_p_plunger_m, bool following) noexcept;

  [[nodiscard]] std::uint64_t samples() const noexcept { return samples_; }          ///< scored
  [[nodiscard]] std::uint64_t off_samples() const noexcept { return off_samples_; }  ///< left it
  [[nodiscard]] std::uint64_t stretches() const noexcept { return stretches_; }      ///< times left
  [[nodiscard]] double longest_off_s() const noexcept { return longest_off_s_; }     ///< [s]
  [[nodiscard]] double furthest_past_m() const noexcept { return furthest_past_m_; }  ///< [m]

 private:
  Eigen::Vector3d axis_;
  std::uint64_t samples_{0};
  std::uint64_t off_samples_{0};
  std::uint64_t stretches_{0};
  double off_since_s_{0.0};
  bool off_{false};
  double longest_off_s_{0.0};
  double furthest_past_m_{0.0};
};

/// {"samples", "off_samples", "off_share", "stretches", "longest_off_s", "furthest_past_m"} and
/// a one-line text.
[[nodiscard]] SummarySection contact_section(const EncoderContact& contact);

}  // namespace teleop::app
