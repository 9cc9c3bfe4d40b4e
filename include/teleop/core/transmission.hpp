#pragma once
// Joint angle q ↔ motor angle γ through the tendon-sheath drive: γ = ratio·q + offset per joint.
// The ratio carries the sign (a motor mounted the other way has a negative ratio). Ticks are the
// driver's business: this stays in radians.

#include <utility>

#include <teleop/core/types.hpp>

namespace teleop::core {

struct TransmissionParams {
  JointVector ratio{JointVector::Ones()};       ///< motor rad per joint rad (non-zero, signed)
  JointVector offset_rad{JointVector::Zero()};  ///< motor angle at joint zero [rad]
};

class Transmission {
 public:
  explicit Transmission(TransmissionParams params) noexcept : params_(std::move(params)) {}

  [[nodiscard]] JointVector motor_from_joint(const JointVector& q_rad) const noexcept {
    return params_.ratio.cwiseProduct(q_rad) + params_.offset_rad;
  }
  [[nodiscard]] JointVector joint_from_motor(const JointVector& gamma_rad) const noexcept {
    return (gamma_rad - params_.offset_rad).cwiseQuotient(params_.ratio);
  }
  /// Motor speed for a joint speed (the ratio's magnitude; speeds are unsigned).
  [[nodiscard]] JointVector motor_speed(const JointVector& joint_speed_rad_s) const noexcept {
    return params_.ratio.cwiseAbs().cwiseProduct(joint_speed_rad_s);
  }
  [[nodiscard]] const TransmissionParams& params() const noexcept { return params_; }

 private:
  TransmissionParams params_;
};

}  // namespace teleop::core
