// Analytic IK of the dental manipulator (dental paper Eq. 4–6): the wrist centre
// from the tool pose, θ1 (two shoulder branches), θ3 (two elbow roots), θ2, then θ4–θ6 from
// R36 = R03ᵀ·R06 (two wrist branches). Every candidate is checked by the forward kinematics.
#include <algorithm>
#include <cmath>

#include <teleop/core/closed_form.hpp>
#include <teleop/core/ik_tolerances.hpp>
#include <teleop/core/inverse_kinematics.hpp>

#include "ik_candidates.hpp"

namespace teleop::core {
namespace detail {
namespace {

bool valid_target(const Eigen::Isometry3d& t) noexcept {
  if (!t.matrix().allFinite()) return false;
  const Eigen::Matrix3d r = t.linear();
  const double off = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  return off <= kIkOrthonormalityTolerance && r.determinant() > 0.0;
}

/// Rotation error between two rotations: sin of the angle between them (accurate near zero,
/// where the candidates are judged), or 1 + (1 − cos) beyond 90°, so it grows with the angle.
double rotation_error(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) noexcept {
  const Eigen::Matrix3d d = a.transpose() * b;
  const Eigen::Vector3d v{d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1)};
  const double cos_angle = 0.5 * (d.trace() - 1.0);
  return cos_angle > 0.0 ? 0.5 * v.norm() : 2.0 - cos_angle;
}

/// θ6 that completes θ4, θ5 (given by their sines and cosines) to R36 exactly:
/// Rz(θ6) = Ry(θ5)ᵀ·Rz(θ4)ᵀ·R36. Near θ5 = 0 the ZYZ extraction of θ4 and θ6 each carries an
/// error of about ε/sin θ5 (1e-6 rad at 1e-10), and independent errors in the two would miss
/// the pose by as much; θ6 taken from the θ4 actually chosen leaves an error of about ε.
double completing_theta6(const Eigen::Matrix3d& r, double s4, double c4, double s5,
                         double c5) noexcept {
  const double a0 = c4 * r(0, 0) + s4 * r(1, 0);   // (Rz(θ4)ᵀ·R)(0, 0)
  const double a1 = -s4 * r(0, 0) + c4 * r(1, 0);  // (Rz(θ4)ᵀ·R)(1, 0)
  return std::atan2(a1, c5 * a0 - s5 * r(2, 0));   // rows 0 and 1 of Ry(θ5)ᵀ·(…), column 0
}

/// θ4, θ5 of the ZYZ angles of R36 = Rz(θ4)·Ry(θ5)·Rz(θ6) for each wrist branch, with the sines
/// and cosines θ6 is completed from; at θ5 ≈ 0 (or π) only θ4 ± θ6 is defined, and θ4 is kept at
/// the current value so the wrist does not spin or flip (the pose then misses by
/// sin θ5 ≤ kIkWristSingularity).
void wrist_angles(double theta4_hint, WristSolutions& w) noexcept {
  const Eigen::Matrix3d& r = w.r36;
  const double s5 = std::hypot(r(0, 2), r(1, 2));
  const double c5 = r(2, 2);
  if (s5 > kIkWristSingularity) {
    // sin and cos of θ4 = atan2(r12, r02) are r12/s5, r02/s5; of θ5 = atan2(s5, c5) are s5, c5
    // (R36 is orthonormal to 1e-9, so s5² + c5² = 1 to that): no trigonometric call.
    const double s4 = r(1, 2) / s5, c4 = r(0, 2) / s5;
    const double t4 = std::atan2(r(1, 2), r(0, 2));
    const double t5 = std::atan2(s5, c5);
    w.theta[0] = {t4, t5};
    w.theta[1] = {wrap_angle(t4 + M_PI), -t5};
    w.sincos[0] = {s4, c4, s5, c5};
    w.sincos[1] = {-s4, -c4, -s5, c5};
    w.count = 2;
  } else {  // R36 ≈ Rz(θ4 + θ6), or Rz(θ4)·Ry(π)·Rz(θ6) (only θ4 − θ6 defined)
    w.theta[0] = {theta4_hint, c5 > 0.0 ? 0.0 : M_PI};
    w.sincos[0] = {std::sin(theta4_hint), std::cos(theta4_hint), 0.0, c5 > 0.0 ? 1.0 : -1.0};
    w.count = 1;
  }
}

/// Joint j's URDF angle q of the model angle θ, wrapped to (−π, π], or with within_limits_of set
/// unwrapped toward it; false (a candidate to drop) when no turn of it is inside the limits.
inline bool joint_angle(const KinematicModel& m, int j, double theta,
                        const JointVector* within_limits_of, double& q) noexcept {
  // q = (θ − offset)·axis_sign, as closed_form::urdf_angles, joint by joint.
  q = wrap_angle((theta - m.zero_offset_rad[j]) * m.axis_sign[j]);
  return within_limits_of == nullptr ||
         unwrap_into_limits(m.limits[static_cast<std::size_t>(j)], (*within_limits_of)[j], q);
}

}  // namespace

bool unwrap_into_limits(const JointLimits& limits, double current, double& q) noexcept {
  double v = current + wrap_angle(q - current);
  if (v > limits.upper_rad) v -= 2.0 * M_PI;
  if (v < limits.lower_rad) v += 2.0 * M_PI;  // at most one of the two shifts can help
  if (v > limits.upper_rad || v < limits.lower_rad) return false;
  q = v;
  return true;
}

double wrap_angle(double a) noexcept {
  // Nearly every input is within one turn: two compares, no library call (remainder is slow).
  if (a > M_PI) {
    a -= 2.0 * M_PI;
  } else if (a <= -M_PI) {
    a += 2.0 * M_PI;
  }
  if (a > M_PI || a <= -M_PI) {  // further out (or NaN): the general form
    a -= 2.0 * M_PI * std::floor((a + M_PI) / (2.0 * M_PI));
    if (a <= -M_PI) a += 2.0 * M_PI;
  }
  return a;
}

double elbow_phi(const KinematicModel& m) noexcept {
  return std::atan2(m.l2_m, m.l3_m);
}

IkStatus arm_solutions(const KinematicModel& m, double phi, const Eigen::Isometry3d& base_T_tool,
                       const JointVector& q_hint, const JointVector* within_limits_of,
                       ArmSolutions& out) noexcept {
  out.count = 0;
  out.rejected_by_limits = false;
  if (!valid_target(base_T_tool)) return IkStatus::kInvalidTarget;
  const JointVector hint =
      q_hint.allFinite() ? closed_form::model_angles(m, q_hint) : JointVector(JointVector::Zero());
  out.theta4_hint = hint[3];

  // Wrist centre: the tool's fixed offset from O6 removed.
  out.base_R_wrist = base_T_tool.linear() * m.wrist_T_tool.linear().transpose();
  const Eigen::Vector3d p =
      base_T_tool.translation() - out.base_R_wrist * m.wrist_T_tool.translation();
  const double radial = std::sqrt(p.x() * p.x() + p.y() * p.y());
  const double z = p.z() - m.l0_m;

  // Elbow: 2·l3·l4·c3 + 2·l2·l4·s3 = r², i.e. A·cos(θ3 − φ) = r².
  const double r2 = radial * radial + z * z - m.l2_m * m.l2_m - m.l3_m * m.l3_m - m.l4_m * m.l4_m;
  const double l23 = std::sqrt(m.l2_m * m.l2_m + m.l3_m * m.l3_m);  // joint 2 to joint 3
  const double amplitude = 2.0 * m.l4_m * l23;
  const double k = r2 / amplitude;
  if (!(std::abs(k) <= 1.0 + kIkReachTolerance)) return IkStatus::kUnreachable;
  const double kc = std::clamp(k, -1.0, 1.0);
  const double sin_delta = std::sqrt((1.0 - kc) * (1.0 + kc));
  const double delta = std::atan2(sin_delta, kc);
  const std::array<double, 2> theta3{wrap_angle(phi + delta), wrap_angle(phi - delta)};
  // cos, sin of φ ± δ by the sum formulas: the lever (a, b) of joint 3 in the arm plane.
  const double c_phi = m.l3_m / l23, s_phi = m.l2_m / l23;
  const std::array<double, 2> lever_a{m.l3_m + m.l4_m * (c_phi * kc - s_phi * sin_delta),
                                      m.l3_m + m.l4_m * (c_phi * kc + s_phi * sin_delta)};
  const std::array<double, 2> lever_b{m.l2_m + m.l4_m * (s_phi * kc + c_phi * sin_delta),
                                      m.l2_m + m.l4_m * (s_phi * kc - c_phi * sin_delta)};

  // Shoulder: θ1 or θ1 + π (the arm reaches back over the base, ρ < 0).
  const bool on_axis = !(radial > kIkShoulderSingularity_m);
  const double theta1 = on_axis ? hint[0] : std::atan2(p.y(), p.x());
  out.c1 = on_axis ? std::cos(theta1) : p.x() / radial;
  out.s1 = on_axis ? std::sin(theta1) : p.y() / radial;
  const std::array<double, 2> shoulder{theta1, wrap_angle(theta1 + M_PI)};
  const std::array<double, 2> rho{radial, -radial};
  // θ2 = atan2(z', ρ) − atan2(b, a): the lever's angle depends on the elbow root only. Each
  // angle is taken only for a shoulder and elbow whose own joint is inside the limits.
  std::array<double, 2> beta{};
  std::array<bool, 2> have_beta{false, false};
  std::array<double, 2> q3{};
  std::array<bool, 2> elbow_inside{};
  for (std::size_t e = 0; e < 2; ++e) {
    elbow_inside[e] = joint_angle(m, 2, theta3[e], within_limits_of, q3[e]);
  }
  out.rejected_by_limits = !elbow_inside[0] || !elbow_inside[1];
  for (std::size_t s = 0; s < 2; ++s) {
    double q1 = 0.0;
    if (!joint_angle(m, 0, shoulder[s], within_limits_of, q1)) {
      out.rejected_by_limits = true;
      continue;
    }
    const double alpha = std::atan2(z, rho[s]);
    for (std::size_t e = 0; e < 2; ++e) {
      if (!elbow_inside[e]) continue;
      if (!have_beta[e]) beta[e] = std::atan2(lever_b[e], lever_a[e]);
      have_beta[e] = true;
      ArmCandidate& c = out.arm[static_cast<std::size_t>(out.count)];
      c.theta << shoulder[s], wrap_angle(alpha - beta[e]), theta3[e], 0.0, 0.0, 0.0;
      c.q << q1, 0.0, q3[e], 0.0, 0.0, 0.0;
      if (!joint_angle(m, 1, c.theta[1], within_limits_of, c.q[1])) {
        out.rejected_by_limits = true;
        continue;
      }
      c.sign = s == 0 ? 1.0 : -1.0;
      c.order = static_cast<int>(2 * s + e);
      ++out.count;
    }
  }
  return IkStatus::kOk;
}

int wrist_solutions(const KinematicModel& m, const ArmCandidate& arm,
                    const JointVector* within_limits_of, ArmSolutions& out,
                    WristSolutions& wrist) noexcept {
  const double t23 = arm.theta[1] + arm.theta[2];
  const double s23 = std::sin(t23), c23 = std::cos(t23);
  wrist.r36 = closed_form::base_R_3(arm.sign * out.s1, arm.sign * out.c1, s23, c23).transpose() *
              out.base_R_wrist;
  wrist_angles(out.theta4_hint, wrist);
  int count = 0;
  for (int w = 0; w < wrist.count; ++w) {
    const auto b = static_cast<std::size_t>(w);
    JointVector& q = wrist.q[static_cast<std::size_t>(count)];
    q = arm.q;
    if (joint_angle(m, 3, wrist.theta[b][0], within_limits_of, q[3]) &&
        joint_angle(m, 4, wrist.theta[b][1], within_limits_of, q[4])) {
      wrist.sincos[static_cast<std::size_t>(count++)] = wrist.sincos[b];
    } else {
      out.rejected_by_limits = true;
    }
  }
  wrist.count = count;
  return count;
}

bool complete_wrist(const KinematicModel& m, const JointVector* within_limits_of, ArmSolutions& out,
                    WristSolutions& wrist, int i) noexcept {
  const auto n = static_cast<std::size_t>(i);
  const std::array<double, 4>& sc = wrist.sincos[n];
  const double theta6 = completing_theta6(wrist.r36, sc[0], sc[1], sc[2], sc[3]);
  if (joint_angle(m, 5, theta6, within_limits_of, wrist.q[n][5])) return true;
  out.rejected_by_limits = true;
  return false;
}

closed_form::ArmPose arm_of(const KinematicModel& m, const JointVector& q) noexcept {
  const JointVector theta = closed_form::model_angles(m, q);
  return closed_form::arm_pose(m, theta[0], theta[1], theta[2]);
}

bool passes_fk_check(const KinematicModel& m, const closed_form::ArmPose& arm, const JointVector& q,
                     const Eigen::Isometry3d& base_T_tool, double& position_error_m,
                     double& rotation_error_rad) noexcept {
  const Eigen::Isometry3d fk =
      closed_form::tool_pose(arm, closed_form::model_angles(m, q), m.wrist_T_tool);
  position_error_m = (fk.translation() - base_T_tool.translation()).norm();
  rotation_error_rad = rotation_error(fk.linear(), base_T_tool.linear());
  return position_error_m <= kIkFkCheckPosition_m && rotation_error_rad <= kIkFkCheckRotation_rad;
}

}  // namespace detail

InverseKinematics::InverseKinematics(const KinematicModel& model, const IkSelectionWeights& weights)
    : kinematics_(model), weights_(weights), elbow_phi_rad_(detail::elbow_phi(model)) {}

IkStatus InverseKinematics::solve_all(const Eigen::Isometry3d& base_T_tool,
                                      const JointVector& q_hint, IkSolutions& out) const noexcept {
  out.count = 0;
  const KinematicModel& m = kinematics_.model();
  detail::ArmSolutions arms;
  const IkStatus status =
      detail::arm_solutions(m, elbow_phi_rad_, base_T_tool, q_hint, nullptr, arms);
  if (status != IkStatus::kOk) return status;
  for (int a = 0; a < arms.count; ++a) {
    const detail::ArmCandidate& arm = arms.arm[static_cast<std::size_t>(a)];
    detail::WristSolutions wrist;
    const int n = detail::wrist_solutions(m, arm, nullptr, arms, wrist);
    const closed_form::ArmPose arm_pose = detail::arm_of(m, arm.q);
    for (int w = 0; w < n; ++w) {
      if (!detail::complete_wrist(m, nullptr, arms, wrist, w)) continue;
      const JointVector& qw = wrist.q[static_cast<std::size_t>(w)];
      double e_p = 0.0, e_r = 0.0;
      if (detail::passes_fk_check(m, arm_pose, qw, base_T_tool, e_p, e_r)) {
        out.q[static_cast<std::size_t>(out.count++)] = qw;
      }
    }
  }
  return out.count > 0 ? IkStatus::kOk : IkStatus::kUnreachable;
}

}  // namespace teleop::core
