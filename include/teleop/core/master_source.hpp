#pragma once
// The master side of Fig. 3 (X_m): one sample a tick, whatever produces it. The built-in
// reference generator and a replayed recording implement it today; a DDS or UDP master plugs in
// the same way (its receive thread fills a LatestValue, its read() takes the newest sample).

#include <cstdint>

#include <teleop/core/types.hpp>

namespace teleop::core {

/// The buttons every master reports the same way (the UDP datagram's bits, the DDS Joy's
/// buttons[i], a replay recording's mask).
inline constexpr std::uint32_t kMasterButtonClutch = 1U << 0U;  ///< bit 0: the clutch
inline constexpr std::uint32_t kMasterButtonEnable = 1U << 1U;  ///< bit 1: enable (deadman)

/// One master sample X_m.
struct MasterSample {
  double stamp_s{0.0};  ///< when the sample was taken, on the controller's clock [s]
  Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};  ///< master pose in its own frame
  bool clutch{false};  ///< clutch pressed: the slave holds while it is
  /// The master's enable (deadman) button pressed: the slave holds while it is not. A source
  /// without one (the reference generator) reports true.
  bool enabled{true};
  std::uint32_t buttons{0};  ///< other buttons, bit i = button i (pass-through)
  double joint_rad{0.0};     ///< joint-space drive: the driven joint's displacement [rad]
  /// The source's count of sender sessions it took (UDP): a change re-anchors the mapping, as a
  /// clutch press and release do, so a new sender never moves the slave by where it starts.
  std::uint32_t session{0};
  bool valid{false};  ///< false until the source has produced a sample
};

class MasterSource {
 public:
  virtual ~MasterSource() = default;
  MasterSource() = default;
  MasterSource(const MasterSource&) = delete;
  MasterSource& operator=(const MasterSource&) = delete;
  MasterSource(MasterSource&&) = delete;
  MasterSource& operator=(MasterSource&&) = delete;

  /// The newest sample at time t since following began [s]. Called on the loop thread: no
  /// allocation, no lock, no exception. A source with nothing new leaves stamp_s old, so the
  /// controller's watchdog sees its age.
  virtual void read(double time_s, MasterSample& sample) noexcept = 0;
  /// The mapping's scales changed (live tuning), called on the loop thread at the tick boundary
  /// that applies them: a source that judges samples against them (the jump check) takes them.
  /// Wait-free; nothing to do for a source that checks nothing.
  virtual void rescale(double /*scale_position*/, double /*scale_rotation*/) noexcept {}
};

}  // namespace teleop::core
