#pragma once
// Internal to teleop_core: the analytic candidates with their FK errors, shared by solve_all
// (inverse_kinematics.cpp) and the selection (ik_selection.cpp).

#include <array>

#include <teleop/core/inverse_kinematics.hpp>

namespace teleop::core::detail {

/// FK error of each candidate against the target.
struct CandidateErrors {
  std::array<double, kMaxIkSolutions> position_m{};  ///< |p_FK − p_target| [m]
  std::array<double, kMaxIkSolutions>
      rotation_rad{};  ///< sin of the angle R_FKᵀ·R_target, ≈ the angle [rad]
};

/// Every analytic solution that passes the FK check, URDF angles wrapped to (−π, π]. With
/// within_limits_of set (the selection), each joint is instead unwrapped by 2π toward it and a
/// candidate outside the joint limits is dropped before its FK check (kOutsideLimits when
/// nothing is left for that reason).
IkStatus solve_candidates(const Kinematics& kinematics, const Eigen::Isometry3d& base_T_tool,
                          const JointVector& q_hint, IkSolutions& out, CandidateErrors& errors,
                          const JointVector* within_limits_of) noexcept;

/// q unwrapped by 2π toward current and inside the limits; false (q untouched) if no shift fits.
[[nodiscard]] bool unwrap_into_limits(const JointLimits& limits, double current,
                                      double& q) noexcept;

/// Angle wrapped to (−π, π] [rad].
[[nodiscard]] double wrap_angle(double a) noexcept;

}  // namespace teleop::core::detail
