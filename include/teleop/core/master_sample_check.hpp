#pragma once
// The gate every external master sample (UDP, DDS) passes before it may become X_m: a raw sample
// as received — its quaternion not yet normalised, so a non-unit one is seen — is accepted into a
// MasterSample or rejected with one reason, and every reason is counted.
//
// The jump limit is the mapping's own step limit turned into a speed: a sample is a jump when the
// slave motion it asks for, s_p·|ΔP| and s_r·|ΔR|, exceeds max_translation_step_m and
// max_rotation_step_rad per tick over the time since the last accepted sample (at least one tick).
// Scaling by that time, not per sample, lets a slow sender move as fast as a fast one, and lets
// the check recover by itself after a real jump: the allowance grows while samples are refused.

#include <array>
#include <cstdint>

#include <teleop/core/master_slave_mapping.hpp>
#include <teleop/core/master_source.hpp>

namespace teleop::core {

/// One master sample as it arrived, before any normalisation.
struct RawMasterSample {
  double stamp_s{0.0};                 ///< when it was taken, on receive_s's clock [s]
  std::array<double, 3> position_m{};  ///< master position [m]
  std::array<double, 4> quaternion_xyzw{0.0, 0.0, 0.0, 1.0};  ///< orientation, x y z w as sent
  bool clutch{false};                                         ///< clutch pressed
  std::uint32_t buttons{0};                                   ///< bit i = button i
};

/// Why a sample was refused; kNone = accepted.
enum class MasterReject : std::uint8_t {
  kNone = 0,           ///< accepted
  kNonFinite,          ///< a NaN or infinity in the stamp, position, quaternion or receive time
  kNonUnitQuaternion,  ///< | |q| − 1 | beyond unit_quaternion_tolerance
  kStale,              ///< received more than max_age_s after its stamp
  kFuture,             ///< stamped more than max_age_s after it was received
  kOutOfOrder,         ///< stamp not later than the last accepted one (a duplicate or reordered)
  kJump,               ///< moves the slave faster than the mapping's step limits allow
};
inline constexpr std::size_t kMasterRejectCount = 7;  ///< number of MasterReject values

/// The name used in the summary and diagnostics ("non_finite", ...); "none" for kNone.
[[nodiscard]] const char* name_of(MasterReject reason) noexcept;

/// 1e-3 admits a quaternion sent in single precision or renormalised coarsely by a bridge, and
/// refuses anything that is not meant to be a rotation.
inline constexpr double kUnitQuaternionTolerance = 1e-3;

struct MasterCheckParams {
  double unit_quaternion_tolerance{kUnitQuaternionTolerance};  ///< allowed | |q| − 1 | [-]
  double max_age_s{0.05};      ///< oldest (and most future) stamp accepted, vs receive time [s]
  double tick_s{0.001};        ///< the loop period the step limits are per [s]
  double scale_position{1.0};  ///< s_p, as MappingParams [-]
  double scale_rotation{1.0};  ///< s_r, as MappingParams [-]
  double max_translation_step_m{0.002};  ///< slave translation per tick, as MappingParams [m]
  double max_rotation_step_rad{0.02};    ///< slave rotation per tick, as MappingParams [rad]
};

/// The mapping's scales, which live tuning changes while the check runs.
struct MasterCheckScales {
  double position{1.0};  ///< s_p [-]
  double rotation{1.0};  ///< s_r [-]
};

/// The check's parameters from the mapping's (scales and step limits), the tick and a max age.
[[nodiscard]] MasterCheckParams master_check_params(const MappingParams& mapping, double tick_s,
                                                    double max_age_s) noexcept;

/// How many samples were accepted and how many refused for each reason.
struct MasterCheckCounts {
  std::uint64_t accepted{0};                                 ///< samples accepted
  std::array<std::uint64_t, kMasterRejectCount> rejected{};  ///< by MasterReject; [0] unused
  [[nodiscard]] std::uint64_t rejected_total() const noexcept;
};

class MasterSampleCheck {
 public:
  explicit MasterSampleCheck(const MasterCheckParams& params) noexcept;

  /// Checks raw, received at receive_s (the clock of raw.stamp_s); on kNone fills out (pose with
  /// the normalised quaternion, valid = true), otherwise leaves out untouched. Counts the result.
  MasterReject update(const RawMasterSample& raw, double receive_s, MasterSample& out) noexcept;

  /// Forgets the last accepted sample (a sender that restarted): the next one has nothing to be
  /// ordered or jump-checked against. The counts stay.
  void reset() noexcept { has_last_ = false; }
  /// The mapping's scales changed (live tuning): the jump limit follows them from the next sample.
  void rescale(const MasterCheckScales& scales) noexcept {
    params_.scale_position = scales.position;
    params_.scale_rotation = scales.rotation;
  }

  [[nodiscard]] const MasterCheckCounts& counts() const noexcept { return counts_; }
  [[nodiscard]] const MasterCheckParams& params() const noexcept { return params_; }

 private:
  [[nodiscard]] MasterReject classify(const RawMasterSample& raw, double receive_s) const noexcept;

  MasterCheckParams params_;
  MasterCheckCounts counts_;
  bool has_last_{false};
  double last_stamp_s_{0.0};
  Eigen::Vector3d last_position_m_{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond last_orientation_{Eigen::Quaterniond::Identity()};
};

}  // namespace teleop::core
