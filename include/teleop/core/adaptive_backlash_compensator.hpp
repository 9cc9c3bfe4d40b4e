#pragma once
// The cable-conduit paper's adaptive backlash compensation (Do et al. 2014, Sec. 2.3, Eq. 1–6)
// for one joint, on output feedback, made stable as a sampled law. The plant is read as
// y = c·u + D (slope c > 0, disturbance D: the backlash, changing with the sheath's bend). With
// e = y − y_r, ω = e + α·∫e, χ̂ ≈ 1/c and D̂ bounding |D|:
//
//   ū  = y_r − k·ω − sgn_ε(ω)·D̂          sgn_ε(ω) = ω/(|ω| + ε)
//   u  = χ̂·ū
//   χ̂ ← P[χmin, χmax](χ̂ − δ1·y_r·ω·dt)     (Eq. 5 on its identifying term: below)
//   D̂ ← P[0, Dmax](D̂ + δ2·|ω|·dt)         (Eq. 6)
//
// What differs from the continuous law, and why (the sampled loop diverges as printed):
// - No −ė/α term. It cancels ė in ω̇ only for a plant that answers u at once; through a servo
//   with a lag it is a derivative on the measured error, a gain of 1/(α·dt) = 200 at 1 kHz on
//   the last tick's change, and an algebraic loop through the plant. Without it the error is
//   still driven down, by the proportional term on ω (about (1 + k)× less for fast disturbances)
//   and by the integral in ω for slow ones.
// - Projection onto [χmin, χmax] and [0, Dmax], not leakage: as printed D̂ only grows. Projection
//   keeps the Lyapunov argument (a projected step never moves an estimate away from a true value
//   inside the set) and leaves no bias while inside; leakage pulls D̂ toward 0 all the time,
//   which is an under-compensated backlash in the steady state.
// - χ̂ adapts on the reference alone, χ̂ ← χ̂ − δ1·y_r·ω·dt. Eq. 5's −δ1·ū·ω also holds
//   δ1·(k·ω² + sgn_ε(ω)·D̂·ω), which is never negative: with the residual error a backlash always
//   leaves, χ̂ climbs to its bound and takes the loop gain with it (on the bench it then
//   oscillated). The y_r part is the one that identifies 1/c.
// - The switching width ε and Dmax against the sample rate: near ω = 0 the smoothed switch is a
//   gain Dmax/ε on ω, on top of k. A first-order servo lag τ sampled at dt tolerates a loop gain
//   below G = (1 + a)/(1 − a), a = e^(−dt/τ) (20 for τ = 10 ms at 1 kHz: stable_gain_limit()).
//   In the sweep over k, Dmax/ε and τ (tools/adaptive-sweep) the law held wherever
//   c·χ̂·(k + Dmax/ε) ≤ 0.6·G; the defaults (the paper's k, α, δ1, δ2; ε = 0.05 rad, Dmax = 0.1 rad:
//   k + Dmax/ε = 17) need τ ≥ 14 ms and a motor that is not speed-limited (a DYNAMIXEL at
//   4.8 rad/s holds only k ≈ 2).
// - The command saturates (the motor can follow no faster than the guards allow): u is clamped
//   to the bounds the input gives, and while it is, ∫e does not grow in the direction that
//   drives u further out, and χ̂ and D̂ do not adapt (conditional integration). Otherwise the
//   error the motor cannot remove while it is saturated is stored in ∫e and in the estimates
//   and released as an overshoot when the saturation ends.
// Positions are displacements from the joint's home (u = y = y_r = 0 there): χ̂ scales u.

#include <cstdint>
#include <limits>

namespace teleop::core {

struct AdaptiveBacklashParams {
  double k{15.0};                       ///< gain on ω [-] (paper: 15)
  double alpha{5.0};                    ///< integral weight α in ω = e + α∫e [1/s] (paper: 5)
  double delta1{10.0};                  ///< adaptation rate δ1 of χ̂ [1/(rad²·s)] (paper: 10)
  double delta2{10.0};                  ///< adaptation rate δ2 of D̂ [1/s] (paper: 10)
  double switching_width_rad{0.05};     ///< ε of sgn_ε(ω) = ω/(|ω| + ε) [rad] (paper: 0.01)
  double chi_initial{1.0};              ///< χ̂(0) [-] (paper: 1)
  double chi_min{0.5};                  ///< lower bound of χ̂ [-]
  double chi_max{2.0};                  ///< upper bound of χ̂ [-]
  double disturbance_initial_rad{0.0};  ///< D̂(0) [rad] (paper: 0)
  double disturbance_max_rad{0.1};      ///< upper bound Dmax of D̂ [rad]
};

struct AdaptiveBacklashInput {
  double reference_rad{0.0};  ///< y_r, the master's joint displacement from home [rad]
  double output_rad{0.0};     ///< y, the measured joint output's displacement from home [rad]
  double dt_s{0.001};         ///< time since the last update [s]
  double command_min_rad{-std::numeric_limits<double>::infinity()};  ///< u's lower bound [rad]
  double command_max_rad{std::numeric_limits<double>::infinity()};   ///< u's upper bound [rad]
};

struct AdaptiveBacklashOutput {
  double command_rad{0.0};      ///< u, the drive input to command (joint units, from home) [rad]
  double error_rad{0.0};        ///< e = y − y_r [rad]
  double omega_rad{0.0};        ///< ω = e + α·∫e [rad]
  double chi{1.0};              ///< χ̂ after this update [-]
  double disturbance_rad{0.0};  ///< D̂ after this update [rad]
  bool saturated{false};  ///< u was clamped to its bounds: ∫e held outward, χ̂ and D̂ held
};

enum class AdaptiveBacklashResult : std::uint8_t {
  kOk,            ///< command computed, estimates updated
  kInvalidInput,  ///< non-finite input, dt ≤ 0 or no command between the bounds: command = y_r,
                  ///< state unchanged
};

class AdaptiveBacklashCompensator {
 public:
  explicit AdaptiveBacklashCompensator(const AdaptiveBacklashParams& params = {}) noexcept;

  /// Back to χ̂(0), D̂(0) and ∫e = 0 (on enable, or after a fault).
  void reset() noexcept;

  AdaptiveBacklashResult update(const AdaptiveBacklashInput& input,
                                AdaptiveBacklashOutput& output) noexcept;

  [[nodiscard]] double chi() const noexcept { return chi_; }                        ///< χ̂ [-]
  [[nodiscard]] double disturbance_rad() const noexcept { return d_hat_; }          ///< D̂ [rad]
  [[nodiscard]] double error_integral_rad_s() const noexcept { return integral_; }  ///< ∫e
  [[nodiscard]] const AdaptiveBacklashParams& params() const noexcept { return params_; }

  /// Largest proportional gain a first-order servo lag τ [s] sampled at dt [s] tolerates:
  /// (1 + a)/(1 − a), a = e^(−dt/τ); ∞ for τ = ∞, 1 for τ = 0.
  [[nodiscard]] static double stable_gain_limit(double lag_s, double dt_s) noexcept;
  /// The law's gain near ω = 0 as the sampled loop sees it: χmax·(k + Dmax/ε) (for c = 1).
  [[nodiscard]] double peak_loop_gain() const noexcept;

 private:
  AdaptiveBacklashParams params_;
  double chi_{1.0};
  double d_hat_{0.0};
  double integral_{0.0};
};

}  // namespace teleop::core
