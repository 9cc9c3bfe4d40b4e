#pragma once
// What the tool touches, along one axis n of base_link (the paper's bench: Sec. V, Fig. 4).
// The force on the tool is F = −f·n with f ≥ 0 a function of the penetration d = n·(p − p_contact):
//   free space:       f = 0
//   linear encoder:   f = max(0, preload + k·d)   the spring-loaded plunger follows the tool back
//                                                  until its spring is relaxed, at d = −preload/k,
//                                                  and stops there: a tool retracted further has
//                                                  left it, and the encoder reads its end
//   stiff plate:      f = max(0, k·d)             contact only when pressed
// p_contact is where the tool rests when the plant starts (the paper's zero at first contact),
// offset by contact_offset_m along n.

#include <teleop/core/types.hpp>

namespace teleop::hw::sim {

enum class EnvironmentKind {
  kFreeSpace,      ///< nothing to touch
  kLinearEncoder,  ///< spring-loaded linear encoder (KTR2-15mm): touching to its plunger's end
  kStiffPlate,     ///< aluminium plate, one-sided contact
};

struct EnvironmentParams {
  EnvironmentKind kind{EnvironmentKind::kFreeSpace};    ///< which object
  Eigen::Vector3d base_axis{Eigen::Vector3d::UnitX()};  ///< unit push direction n in base_link
  double stiffness_N_per_m{0.0};                        ///< spring or plate stiffness k [N/m]
  double preload_N{0.0};                                ///< encoder spring force at d = 0 [N]
  double contact_offset_m{0.0};  ///< contact point along n from the tool's rest position [m]
};

class Environment {
 public:
  explicit Environment(EnvironmentParams params = {}) noexcept;

  /// Fixes the contact point from the tool's rest position at start.
  void anchor(const Eigen::Vector3d& base_p_tool_rest) noexcept;

  /// Penetration d [m] of a tool position along n.
  [[nodiscard]] double penetration_m(const Eigen::Vector3d& base_p_tool) const noexcept;
  /// Force magnitude f(d) ≥ 0 [N], pushing the tool along −n.
  [[nodiscard]] double force_magnitude_N(double penetration_m) const noexcept;
  /// Force magnitude before the one-sided clamp (negative: out of contact) [N]; the plant's
  /// implicit step solves against this affine law.
  [[nodiscard]] double affine_force_N(double penetration_m) const noexcept;
  /// What the encoder reads along n [m]: the linear encoder's plunger follows the tool to the
  /// end of its travel (where its spring is relaxed, d = −preload/k) and holds there, so the
  /// reading is max(d, −preload/k); for the other kinds, d itself.
  [[nodiscard]] double reading_m(double penetration_m) const noexcept;
  /// Stiffness of the affine law [N/m] (0 in free space).
  [[nodiscard]] double stiffness_N_per_m() const noexcept;

  [[nodiscard]] const Eigen::Vector3d& axis() const noexcept { return params_.base_axis; }
  [[nodiscard]] const EnvironmentParams& params() const noexcept { return params_; }

 private:
  EnvironmentParams params_;
  Eigen::Vector3d base_p_contact_{Eigen::Vector3d::Zero()};
};

}  // namespace teleop::hw::sim
