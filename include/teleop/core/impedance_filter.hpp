#pragma once
// Position-based impedance (dental paper, Eq. 9–10): per axis M·ẍ_f + D·ẋ_f + K·x_f = F, with
// x_f = X − X_d the compliant displacement added to the trajectory (X_a = X_s + X_c + X_f).
// Discretised exactly: the force is held over a tick (zero-order hold) and the state advances by
// the 2×2 transition e^{AΔt} and its input matrix, computed once at construction. The filter is
// therefore stable for every positive M, D, K at any rate; an unstable loop can only come from
// the arm and the environment, which the safety monitor watches.
//
// Units: SI. The paper's M = 0.0008258, D, K are in N, mm and s (its trajectories are in mm):
// M [kg] = 1000·M_paper (0.8258 kg, the arm's mass), D [N·s/m] = 1000·D_paper,
// K [N/m] = 1000·K_paper.

#include <array>
#include <cstdint>

#include <teleop/core/types.hpp>

namespace teleop::core {

struct ImpedanceParams {
  /// Axes x y z (force → displacement) then rx ry rz (torque → rotation), in base_link.
  std::array<bool, 6> axis_enabled{true, true, true, false, false, false};
  Vector6d mass{Vector6d::Constant(0.8258)};       ///< M [kg] or [kg·m²]
  Vector6d damping{Vector6d::Constant(1000.0)};    ///< D [N·s/m] or [N·m·s/rad]
  Vector6d stiffness{Vector6d::Constant(1000.0)};  ///< K [N/m] or [N·m/rad]
  double max_displacement_m{0.01};                 ///< bound on each translational x_f [m]
  double max_rotation_rad{0.1};                    ///< bound on each rotational x_f [rad]
};

/// One axis's exact discrete step: [x, v]⁺ = Φ·[x, v] + Γ·F.
struct ImpedanceStep {
  Eigen::Matrix2d phi{Eigen::Matrix2d::Identity()};  ///< e^{AΔt}
  Eigen::Vector2d gamma{Eigen::Vector2d::Zero()};    ///< ∫₀^Δt e^{As}·B ds
};

/// Φ and Γ of M·ẍ + D·ẋ + K·x = F for a tick Δt (M > 0, D ≥ 0, K ≥ 0).
[[nodiscard]] ImpedanceStep impedance_step(double mass, double damping, double stiffness,
                                           double dt_s);

struct ImpedanceOutput {
  Vector6d displacement{Vector6d::Zero()};  ///< X_f: [m] × 3 then [rad] × 3, base_link
  Vector6d velocity{Vector6d::Zero()};      ///< Ẋ_f [m/s] × 3 then [rad/s] × 3
  std::uint8_t saturated{0};                ///< bit i: axis i is at its bound
};

/// Φ and Γ of every enabled axis (disabled axes: identity, zero). Throws ParameterError (a
/// std::invalid_argument naming impedance.mass, .damping or .stiffness) for M ≤ 0, D < 0 or
/// K < 0 on an enabled axis, and (naming impedance.mass) for M, D, K whose step is not finite or
/// would grow X_f (ratios beyond double's range, such as M = 1e-300 with K = 1e10).
[[nodiscard]] std::array<ImpedanceStep, 6> impedance_steps(const ImpedanceParams& params,
                                                           double dt_s);

class ImpedanceFilter {
 public:
  /// Throws std::invalid_argument for M ≤ 0, D < 0 or K < 0 on an enabled axis (set-up only).
  ImpedanceFilter(const ImpedanceParams& params, double dt_s);

  void reset() noexcept;
  /// New M, D, K (steps = impedance_steps(params, Δt), computed off the loop); the state x_f, ẋ_f
  /// is kept, so X_f stays continuous and moves to the new equilibrium at the new dynamics.
  void retune(const ImpedanceParams& params, const std::array<ImpedanceStep, 6>& steps) noexcept;
  /// base_w: the wrench at tool0 in base_link's axes, force first [N, N·m].
  void update(const Vector6d& base_w, ImpedanceOutput& output) noexcept;

  [[nodiscard]] const ImpedanceStep& step(int axis) const noexcept {
    return steps_[static_cast<std::size_t>(axis)];
  }

 private:
  ImpedanceParams params_;
  std::array<ImpedanceStep, 6> steps_{};
  std::array<Eigen::Vector2d, 6> state_{};
};

}  // namespace teleop::core
