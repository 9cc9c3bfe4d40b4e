#pragma once
// Internal to teleop_core: the analytic candidates in two stages (the arm's joints 1–3, then each
// arm candidate's wrist), shared by solve_all (inverse_kinematics.cpp), which takes every
// candidate, and the selection (ik_selection.cpp), which skips the candidates it can already
// rule out.

#include <array>

#include <teleop/core/closed_form.hpp>
#include <teleop/core/inverse_kinematics.hpp>

namespace teleop::core::detail {

inline constexpr int kMaxArmSolutions = 4;  ///< shoulder × elbow

/// Joints 1–3 of one shoulder and elbow branch.
struct ArmCandidate {
  JointVector q;      ///< URDF angles of joints 1–3 [rad]; joints 4–6 zero
  JointVector theta;  ///< the model angles θ1..θ3 they came from [rad]; θ4..θ6 zero
  double sign{1.0};   ///< +1 for θ1, −1 for θ1 + π (the arm reaching back over the base)
  int order{0};       ///< 2·shoulder + elbow: the enumeration order of the exhaustive solver
};

/// The arm candidates of a target, and what their wrists need.
struct ArmSolutions {
  std::array<ArmCandidate, kMaxArmSolutions> arm{};  ///< valid up to count
  int count{0};                                      ///< number of arm candidates
  bool rejected_by_limits{false};  ///< a candidate was dropped for the joint limits
  Eigen::Matrix3d base_R_wrist;    ///< frame 6's target orientation in base
  double s1{0.0};                  ///< sin θ1 of the first shoulder branch [1]
  double c1{1.0};                  ///< cos θ1 of the first shoulder branch [1]
  double theta4_hint{0.0};         ///< θ4 kept at the wrist singularity [rad]
};

/// φ = atan2(l2, l3), the angle of joint 3's offset lever at θ3 = 0 [rad] (a constant of the
/// model, taken once).
[[nodiscard]] double elbow_phi(const KinematicModel& m) noexcept;

/// Joints 1–3 of every shoulder and elbow branch, URDF angles wrapped to (−π, π]; with
/// within_limits_of set (the selection), each joint is instead unwrapped by 2π toward it and a
/// candidate outside the joint limits is dropped. kInvalidTarget or kUnreachable, else kOk (even
/// when every candidate was dropped).
IkStatus arm_solutions(const KinematicModel& m, double phi, const Eigen::Isometry3d& base_T_tool,
                       const JointVector& q_hint, const JointVector* within_limits_of,
                       ArmSolutions& out) noexcept;

/// An arm candidate's wrist branches (one at the wrist singularity).
struct WristSolutions {
  std::array<JointVector, 2> q{};  ///< joint vectors [rad]; joint 6 only after complete_wrist
  int count{0};                    ///< number of branches
  Eigen::Matrix3d r36;             ///< frame 6's orientation in frame 3
  std::array<std::array<double, 2>, 2> theta{};   ///< θ4, θ5 of each branch [rad]
  std::array<std::array<double, 4>, 2> sincos{};  ///< sin θ4, cos θ4, sin θ5, cos θ5 [1]
};

/// Joints 4 and 5 of an arm candidate's wrist branches, limited as arm_solutions is; returns
/// their number and sets out.rejected_by_limits on a drop. Joint 6 costs an atan2 and waits for
/// complete_wrist, so that a branch already ruled out does not pay for it.
int wrist_solutions(const KinematicModel& m, const ArmCandidate& arm,
                    const JointVector* within_limits_of, ArmSolutions& out,
                    WristSolutions& wrist) noexcept;

/// Joint 6 of branch i; false (out.rejected_by_limits set) when it is outside the limits.
bool complete_wrist(const KinematicModel& m, const JointVector* within_limits_of, ArmSolutions& out,
                    WristSolutions& wrist, int i) noexcept;

/// The FK check of a candidate q whose arm part of FK is `arm`: its position and rotation errors
/// against the target; true when both are within the check's tolerances.
bool passes_fk_check(const KinematicModel& m, const closed_form::ArmPose& arm, const JointVector& q,
                     const Eigen::Isometry3d& base_T_tool, double& position_error_m,
                     double& rotation_error_rad) noexcept;

/// The arm part of FK(q) (joints 1–3 of q).
[[nodiscard]] closed_form::ArmPose arm_of(const KinematicModel& m, const JointVector& q) noexcept;

/// q unwrapped by 2π toward current and inside the limits; false (q untouched) if no shift fits.
[[nodiscard]] bool unwrap_into_limits(const JointLimits& limits, double current,
                                      double& q) noexcept;

/// Angle wrapped to (−π, π] [rad].
[[nodiscard]] double wrap_angle(double a) noexcept;

}  // namespace teleop::core::detail
