#pragma once
// One joint's pair of tendons in sheaths (cable-conduit paper, Sec. 2.1, Fig. 2), in joint-angle
// units: u is the motor angle mapped to the joint through the nominal ratio, q the joint output.
//
//   u ──[backlash: width b, slope c]── y ──[pretension dead band w, stiffness k]── q ── load τ
//
// The backlash is the friction hysteresis of the sheath: after a reversal the motor must turn
// the friction profile along the sheath around before the far end moves. Its friction part grows
// with the capstan exponent μφ, and so does the compliance, because a load at the joint becomes a
// tension e^(μφ) larger at the motor and the stretch is the integral of the tension profile.
// Both are given at a reference bend angle φ_ref (as measured on the bench) and scaled to φ:
//   b(φ) = b_ref·((1 − s) + s·h(μφ)/h(μφ_ref)),  h(x) = (2·cosh x − 2)/x   (profile reversal)
//   k(φ) = k_ref·g(μφ_ref)/g(μφ),                g(x) = (e^x − 1)/x        (loaded stretch)
// with s the share of b that is sheath friction (the rest is play at the pulleys).
//
// Load-dependent play (optional; off by default): the sheath's friction grows with the tension it
// carries, so the part of the drive that holds the joint's load takes longer to turn its friction
// profile around than the lightly loaded part. The backlash is then two plays in parallel (a
// two-threshold Prandtl–Ishlinskii operator): a share w of the stiffness behind the narrow play b,
// the rest behind a wide play b + β·|τ|·h(μφ)/h(μφ_ref) that grows with the joint's load τ:
//   y = y_n + (1 − w)·(y_w − y_n)
// After a reversal the joint first follows at w of its stiffness (only the narrow part has taken
// up: the soft phase) and at full stiffness once the wide play is crossed; along a stroke the wide
// play's growth with the load makes pressing into a load softer than releasing it (the
// tendon-sheath's direction-dependent stiffness, the loading and unloading lines of its friction
// hysteresis). w = 1 or β = 0 with w = 1 is the single play above.

namespace teleop::hw::sim {

/// The defaults are the dental arm's first calibration (position mode, against the dental paper's
/// uncompensated run alone), and the config's defaults are these; the dental experiments' configs
/// carry the joint re-fit to all of its figures (docs/plant.md, "Every parameter and its source").
struct TendonSheathParams {
  double backlash_rad{0.019};        ///< hysteresis width b at the reference bend angle [rad]
  double slope{1.0};                 ///< backlash slope c, output per input in a stroke [-]
  double stiffness_Nm_per_rad{2.8};  ///< elastic stiffness k at the reference bend [N·m/rad]
  double deadband_rad{0.004};  ///< width w where neither tendon is taut (low pretension) [rad]
  double friction_coefficient{0.1};          ///< tendon-sheath friction μ [-]
  double reference_bend_angle_rad{3.14159};  ///< total sheath bend φ_ref where b, k hold [rad]
  double friction_backlash_share{0.8};       ///< share s of b that is sheath friction [-]
  double load_play_rad_per_Nm{1.2};  ///< growth β of the wide play with the load |τ| [rad/(N·m)]
  double narrow_play_share{0.3};     ///< share w of the stiffness behind the narrow play [-]
  /// Stiction at the joint: the breakaway torque above the Coulomb friction [N·m]. A joint at
  /// rest holds until the cable's torque k·|q_free − q| exceeds it, then slips to q_free.
  double stiction_Nm{0.0};
};

/// Capstan stretch factor g(x) = (e^x − 1)/x, 1 at x = 0.
[[nodiscard]] double capstan_stretch_factor(double mu_phi) noexcept;
/// Friction-profile reversal factor h(x) = (2·cosh x − 2)/x, ≈ x for small x.
[[nodiscard]] double capstan_reversal_factor(double mu_phi) noexcept;

class TendonSheathJoint {
 public:
  explicit TendonSheathJoint(const TendonSheathParams& params = {}) noexcept;

  /// Sets the sheath's total bend angle φ [rad]; b and k follow (the configuration change).
  void set_bend_angle(double bend_angle_rad) noexcept;
  /// Places the joint at rest at input_rad, the backlash centred (as after pretensioning).
  void reset(double input_rad) noexcept;

  /// Drives the backlash with the input u [rad] under the joint's present load τ [N·m] (it widens
  /// the wide play); returns y, the tendon's far-end position.
  double drive(double input_rad, double load_Nm = 0.0) noexcept;
  /// Where a joint loaded by an external torque of sign load_sign rests before the elastic
  /// stretch: the dead band's edge y + sgn·w/2 (the load pulls the slack out; the output is then
  /// q = edge + τ/k).
  [[nodiscard]] double loaded_edge_rad(double load_sign) const noexcept;
  /// The unloaded output: the previous output kept if still within the dead band around y.
  [[nodiscard]] double unloaded_output_rad(double q_previous_rad) const noexcept;
  /// The unloaded output with the joint's stiction: a joint that stopped (its output did not
  /// move in the last step) stays until the cable pulls harder than the breakaway torque.
  double free_output_rad(double q_previous_rad) noexcept;
  [[nodiscard]] bool stuck() const noexcept { return stuck_; }

  [[nodiscard]] double backlash_rad() const noexcept { return backlash_rad_; }  ///< b(φ) [rad]
  /// Width of the wide play under the load τ [rad]: b(φ) + β·|τ|·h(μφ)/h(μφ_ref).
  [[nodiscard]] double wide_backlash_rad(double load_Nm) const noexcept;
  [[nodiscard]] double stiffness_Nm_per_rad() const noexcept { return stiffness_; }  ///< k(φ)
  [[nodiscard]] double compliance_rad_per_Nm() const noexcept { return 1.0 / stiffness_; }
  [[nodiscard]] double far_end_rad() const noexcept { return y_; }  ///< y [rad]
  [[nodiscard]] double bend_angle_rad() const noexcept { return bend_angle_rad_; }
  /// e^(μφ): the motor side's cable tension over the far end's (the capstan equation).
  [[nodiscard]] double capstan_gain() const noexcept { return capstan_gain_; }
  [[nodiscard]] const TendonSheathParams& params() const noexcept { return params_; }

 private:
  TendonSheathParams params_;
  double bend_angle_rad_;
  double backlash_rad_;
  double stiffness_;
  double friction_scale_{1.0};  // h(μφ)/h(μφ_ref): how the friction part of a play scales
  double capstan_gain_;         // e^(μφ), kept with φ: the plant reads it every tick
  double anchor_rad_{0.0};      // input and output at reset: the slope scales displacements from it
  double y_narrow_{0.0};        // far end behind the narrow play
  double y_wide_{0.0};          // far end behind the wide play
  double y_{0.0};
  bool stuck_{true};  // at rest: the breakaway torque holds the joint
};

}  // namespace teleop::hw::sim
