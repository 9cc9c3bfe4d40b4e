#pragma once
// Analytic inverse kinematics (all solutions) and the solution selection of the dental paper's
// Fig. 3. Allocation-free: the solution set is a fixed-size array owned by the caller.

#include <array>

#include <teleop/core/kinematics.hpp>

namespace teleop::core {

enum class IkStatus {
  kOk,             ///< at least one solution inside the joint limits
  kUnreachable,    ///< the wrist centre is outside the arm's reach
  kOutsideLimits,  ///< solutions exist but none inside the joint limits
  kInvalidTarget,  ///< NaN/Inf, or a rotation that is not orthonormal (non-unit quaternion)
};

[[nodiscard]] const char* to_string(IkStatus status) noexcept;

inline constexpr int kMaxIkSolutions = 8;  ///< shoulder × elbow × wrist

struct IkSolutions {
  std::array<JointVector, kMaxIkSolutions> q{};  ///< candidates [rad], valid up to count
  int count{0};                                  ///< number of valid candidates
};

/// Weights of the selection cost w_mu·μ_i + w_nu·ν_i (both terms normalised, dimensionless).
struct IkSelectionWeights {
  double joint_distance{1.0};  ///< weight of μ_i, joint-space distance from the current joints
  double pose_error{1.0};      ///< weight of ν_i, pose error of FK(q_i) against the target
};

class InverseKinematics {
 public:
  InverseKinematics(const KinematicModel& model, const IkSelectionWeights& weights);

  /// Every analytic solution of tool0's pose in base_link, each checked by FK, not yet filtered
  /// by the joint limits. The wrist's free angle at θ5 ≈ 0 is taken from q_hint.
  IkStatus solve_all(const Eigen::Isometry3d& base_T_tool, const JointVector& q_hint,
                     IkSolutions& out) const noexcept;

  /// Selects the candidate of Fig. 3: inside the limits, each joint unwrapped by 2π toward
  /// q_current, smallest weighted μ + ν. q_out is written only when the status is kOk.
  IkStatus solve(const Eigen::Isometry3d& base_T_tool, const JointVector& q_current,
                 JointVector& q_out) const noexcept;

  [[nodiscard]] const Kinematics& kinematics() const noexcept { return kinematics_; }

 private:
  Kinematics kinematics_;
  IkSelectionWeights weights_;
  double elbow_phi_rad_;  ///< atan2(l2, l3), the elbow's lever angle, a constant of the model [rad]
};

}  // namespace teleop::core
