#pragma once
// The safety layer between the actuated trajectory and the motors: a force limit held for N
// ticks, the oscillation detector (on X_f and on the force, per axis), the URDF's joint position
// and velocity limits, the master watchdog and a check of every goal for NaN and range. Faults
// are core::Fault values (none: the goal may go); the watchdog only holds.

#include <array>
#include <cstdint>
#include <optional>

#include <teleop/core/fault.hpp>
#include <teleop/core/kinematic_model.hpp>
#include <teleop/core/oscillation_detector.hpp>

namespace teleop::core {

struct SafetyParams {
  double force_limit_N{15.0};                    ///< |F| at tool0 that is a fault when held [N]
  int force_limit_ticks{10};                     ///< ticks in a row above the limit
  bool oscillation_enabled{true};                ///< run the oscillation detectors
  OscillationParams displacement_oscillation{};  ///< on X_f per axis [m]
  OscillationParams force_oscillation{2.0, 0.5, 0.9, 6};  ///< on F per axis [N]
  double master_timeout_s{0.1};        ///< master sample older than this: hold [s]
  double joint_limit_margin_rad{0.0};  ///< margin inside the URDF position limits [rad]
  double velocity_limit_scale{1.0};    ///< fraction of the URDF velocity limit allowed
};

/// The largest change per tick the velocity guard allows each joint: the URDF speed ×
/// velocity_limit_scale × Δt [rad] (infinite for a model built without a speed limit).
[[nodiscard]] JointVector velocity_guard_steps(const SafetyParams& params,
                                               const std::array<JointLimits, kJointCount>& limits,
                                               double dt_s) noexcept;

class SafetyMonitor {
 public:
  SafetyMonitor(const SafetyParams& params, const std::array<JointLimits, kJointCount>& limits,
                double dt_s) noexcept;

  /// Starts over (on entering following) from the commanded joints.
  void reset(const JointVector& q_rad) noexcept;

  /// True when the master's newest sample is too old (or none has come) at time t.
  [[nodiscard]] bool master_stale(double time_s, double stamp_s, bool valid) const noexcept;
  /// This tick's force for the limit (unfiltered, no deadband: no live key can hide it) [N], the
  /// filtered force at tool0 the impedance follows [N] and X_f (translation [m]); the
  /// oscillation detectors watch the last two.
  [[nodiscard]] std::optional<Fault> check_wrench(const Eigen::Vector3d& limit_force_N,
                                                  const Eigen::Vector3d& force_N,
                                                  const Eigen::Vector3d& displacement_m) noexcept;
  /// A joint target and its motor goal; when allowed the target becomes the velocity reference.
  [[nodiscard]] std::optional<Fault> check_goal(const JointVector& q_rad,
                                                const JointVector& motor_goal_rad) noexcept;

  /// A live change of the force limit (the sender allows only a tighter one).
  void set_force_limit(double force_limit_N) noexcept { params_.force_limit_N = force_limit_N; }
  [[nodiscard]] int ticks_over_force_limit() const noexcept { return over_force_; }
  [[nodiscard]] const SafetyParams& params() const noexcept { return params_; }

 private:
  SafetyParams params_;
  JointVector lower_{};
  JointVector upper_{};
  JointVector max_step_{};                          // velocity limit × dt per joint [rad]
  std::array<OscillationDetector, 6> oscillation_;  // X_f x y z, then F x y z
  JointVector q_last_{JointVector::Zero()};
  int over_force_{0};
};

}  // namespace teleop::core
