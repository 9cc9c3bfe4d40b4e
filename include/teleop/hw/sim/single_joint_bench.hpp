#pragma once
// The cable-conduit paper's single-joint bench (Sec. 3) on the plant's joint model: one
// ServoModel driving one TendonSheathJoint in joint space, unloaded, read by a joint encoder,
// following a master motion of mixed frequencies (about ±0.5 rad), with or without the adaptive
// law, optionally with the sheath's bend changed mid-run. The error is scored on the true joint
// output: e = q − y_r, its peak-to-peak over windows. The adaptive law's tests and
// `adaptive-sweep` (its stability region) run it; set-up code, it allocates its result.

#include <limits>
#include <vector>

#include <teleop/core/adaptive_backlash_compensator.hpp>
#include <teleop/hw/sim/servo_model.hpp>
#include <teleop/hw/sim/tendon_sheath.hpp>

namespace teleop::hw::sim {

/// The master's joint motion: three sines (0.15, 0.4, 1.0 Hz), ramped in over the first 2 s [rad].
[[nodiscard]] double mixed_master_rad(double t);

struct JointLoopParams {
  ServoParams servo{};             ///< the motor (lag, speed, acceleration)
  TendonSheathParams tendon;       ///< the cable pair
  double ratio{2.0};               ///< motor angle per joint angle [-]
  double bend_angle_rad{3.14159};  ///< φ at start [rad]
  double change_time_s{std::numeric_limits<double>::infinity()};  ///< bend change [s]
  double bend_after_rad{3.14159};                                 ///< φ after the change [rad]
  double encoder_ticks_per_turn{16384.0};                         ///< joint encoder resolution
  double duration_s{40.0};                                        ///< run length [s]
  double dt_s{0.001};                                             ///< tick [s]
  bool adaptive{true};                                            ///< the law on (else u = y_r)
  core::AdaptiveBacklashParams law{};                             ///< its parameters
};

/// The cable-conduit paper's bench: a DC motor under its own position loop (a 20 ms lag, none of
/// the DYNAMIXEL's speed limits), a wide backlash (2 m of conduit), slope 0.9, at φ = π.
[[nodiscard]] JointLoopParams conduit_bench();

struct JointLoopResult {
  std::vector<double> error_rad;  ///< e = q − y_r per tick [rad]
  std::vector<double> chi;        ///< χ̂ per tick (1 without the law)
  std::vector<double> d_hat_rad;  ///< D̂ per tick [rad]
  bool finite{true};              ///< every value finite
  double dt_s{0.001};             ///< tick [s]

  /// max e − min e over [t0, t1) [rad].
  [[nodiscard]] double p2p_rad(double t0, double t1) const;
};

/// Runs the bench for p.duration_s.
[[nodiscard]] JointLoopResult run_joint_loop(const JointLoopParams& p);

}  // namespace teleop::hw::sim
