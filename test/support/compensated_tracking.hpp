#pragma once
// TEST AND CALIBRATION SUPPORT ONLY — not the product's compensator (that is core's, composed in
// the controller). It runs the dental paper's tracking test on the plant with Eq. 7–8 applied in
// front of the IK, so the plant can be calibrated against Table II before, and independently of,
// the pipeline: X_a = X_s + X_c, X_c = k·X_s per translational axis, k by the sign of X_s and of
// its change over the last tick:
//   X_s ≥ 0 rising: k1   X_s < 0 falling: k2   X_s ≥ 0 falling: k3   X_s < 0 rising: k4
// X_s is measured from the contact zero (the home pose) along the reference axis n (the paper's
// displacement into the encoder); each axis of base_link gets its own k from its component of
// X_s·n. The run is scored as the daemon scores it (app::TrackingStatistics on the ground truth).

#include <algorithm>
#include <array>
#include <optional>
#include <vector>

#include <teleop/app/report/tracking_statistics.hpp>
#include <teleop/core/inverse_kinematics.hpp>
#include <teleop/core/reference_signal.hpp>
#include <teleop/core/transmission.hpp>
#include <teleop/hw/sim/simulated_rig.hpp>

namespace teleop::testing {

/// Table II's row for one amplitude: k1..k4.
using CompensationRow = std::array<double, 4>;
inline constexpr CompensationRow kTableII5mm{1.90, 1.20, 1.30, 0.60};  ///< 5 mm sine
inline constexpr CompensationRow kTableII6mm{1.75, 1.20, 1.25, 0.60};  ///< 6 mm sine

/// Eq. 8 for one axis: the coefficient for X_s and its change since the last tick.
[[nodiscard]] inline double eq8_coefficient(const CompensationRow& k, double x_s,
                                            double x_s_change) {
  if (x_s >= 0.0) return x_s_change >= 0.0 ? k[0] : k[2];
  return x_s_change < 0.0 ? k[1] : k[3];
}

struct TrackingRun {
  double amplitude_m{0.005};             ///< sine amplitude [m]
  double angular_frequency_rad_s{0.5};   ///< ω [rad/s]
  double duration_s{63.0};               ///< run length [s]
  std::optional<CompensationRow> table;  ///< Eq. 8 coefficients; none: uncompensated
  bool base_axis_signs{false};  ///< signs of X_s's base_link components as they are, not along n
};

struct TrackingResult {
  app::TrackingSummary summary;  ///< the daemon's statistics
  double stroke_min_m{0.0};      ///< lowest measured displacement after the first cycle [m]
  double stroke_max_m{0.0};      ///< highest measured displacement after the first cycle [m]
  double forward_slope{0.0};     ///< least-squares d(measured)/d(desired), X_s ≥ 0 rising [-]
};

/// One tick as the log has it: time, X_s, the IK target (X_a) and the true tool position.
struct TrackingSample {
  double time_s;                ///< [s]
  double desired_m;             ///< X_s along the axis [m]
  Eigen::Vector3d target_m;     ///< IK target in base_link [m]
  Eigen::Vector3d tool_true_m;  ///< tool0 in base_link [m]
};

/// One run at 1 kHz: read motors, reference → X_s (+ X_c) → IK → goal, write, step, score;
/// every tick appended to trace when one is given.
[[nodiscard]] inline TrackingResult run_tracking(const core::KinematicModel& model,
                                                 const hw::sim::TendonSheathPlantParams& plant,
                                                 const TrackingRun& run,
                                                 std::vector<TrackingSample>* trace = nullptr) {
  constexpr double kDt = 0.001;
  hw::sim::SimulatedRig rig(model, plant);
  rig.motors().activate();
  const core::Transmission transmission(plant.transmission);
  core::InverseKinematics ik(model, core::IkSelectionWeights{});
  const Eigen::Vector3d n = plant.environment.base_axis.normalized();
  core::ReferenceParams ref;
  ref.waveform = core::Waveform::kSine;
  ref.amplitude_m = run.amplitude_m;
  ref.angular_frequency_rad_s = run.angular_frequency_rad_s;
  ref.base_axis = n;
  const core::ReferenceSignal reference(ref);
  const Eigen::Isometry3d home = ik.kinematics().base_T_tool(plant.initial_q_rad);
  app::TrackingStatistics stats(n, run.angular_frequency_rad_s);
  hw::MotorState state;
  rig.motors().read(state);
  JointVector q_last = transmission.joint_from_motor(state.position_rad);
  Eigen::Vector3d x_s_last = Eigen::Vector3d::Zero();
  TrackingResult result;
  result.stroke_min_m = 1e9;
  result.stroke_max_m = -1e9;
  const Eigen::Vector3d p_rest = rig.truth().base_p_tool_rest_m;
  const double period_s = 2.0 * 3.141592653589793 / run.angular_frequency_rad_s;
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, count = 0.0;  // phase II's regression
  double d_last = 0.0;
  const int ticks = static_cast<int>(run.duration_s / kDt + 0.5);
  for (int tick = 0; tick < ticks; ++tick) {
    const double t = tick * kDt;
    rig.motors().read(state);
    const double d = reference.value(t);
    // X_s in the paper's sense (into the encoder positive), per axis of base_link.
    const Eigen::Vector3d x_s = d * n;
    Eigen::Vector3d x_a = x_s;
    if (run.table) {
      for (int a = 0; a < 3; ++a) {
        // Along n: an axis's component of X_s·n counts positive into the encoder.
        const double sign = (n[a] < 0.0 && !run.base_axis_signs) ? -1.0 : 1.0;
        const double s = sign * x_s[a];
        const double ds = sign * (x_s[a] - x_s_last[a]);
        x_a[a] += eq8_coefficient(*run.table, s, ds) * x_s[a];
      }
    }
    x_s_last = x_s;
    Eigen::Isometry3d target = home;
    target.translation() += x_a;
    JointVector q;
    if (ik.solve(target, q_last, q) == core::IkStatus::kOk) q_last = q;
    hw::MotorCommand cmd;
    cmd.goal_position_rad = transmission.motor_from_joint(q_last);
    cmd.profile_velocity_rad_s.setZero();  // the motors' highest: the hysteresis measure
    rig.motors().write(cmd);
    rig.step(kDt);
    // Scored on the encoder's reading, as the daemon's summary is.
    stats.add(t, d, rig.truth().base_p_plunger_m, true);
    if (trace != nullptr) trace->push_back({t, d, target.translation(), rig.truth().base_p_tool_m});
    if (t >= period_s) {
      const double m = n.dot(rig.truth().base_p_plunger_m - p_rest);
      result.stroke_min_m = std::min(result.stroke_min_m, m);
      result.stroke_max_m = std::max(result.stroke_max_m, m);
      if (d >= 0.0 && d > d_last) {
        sx += d;
        sy += m;
        sxx += d * d;
        sxy += d * m;
        count += 1.0;
      }
    }
    d_last = d;
  }
  result.summary = stats.compute();
  const double var = count * sxx - sx * sx;
  result.forward_slope = var > 0.0 ? (count * sxy - sx * sy) / var : 0.0;
  return result;
}

}  // namespace teleop::testing
