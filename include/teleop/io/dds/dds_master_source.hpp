#pragma once
// The master over DDS: rt/teleop/master_pose (geometry_msgs/PoseStamped) and
// rt/teleop/master_buttons (sensor_msgs/Joy: buttons[0] is the clutch, buttons[i] bit i of
// MasterSample::buttons, so buttons[1] is the operator's enable). A receive thread takes each
// sample, passes the pose through core::MasterSampleCheck (NaN, non-unit quaternion, stale,
// future or out-of-order stamp, a jump beyond the mapping's step limits: refused and counted)
// and leaves the newest good one in a LatestValue; read(), on the loop thread, only takes it.
// A pose's stamp is ROS time (the wall clock) and is checked against the receiver's wall clock:
// across machines their clocks must agree (chrony/PTP) to within the check's max age.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

#include <teleop/core/latest_value.hpp>
#include <teleop/core/master_sample_check.hpp>
#include <teleop/core/master_source.hpp>
#include <teleop/io/dds/participant.hpp>

namespace teleop::io::dds {

/// The counts of the source, readable from any thread.
struct MasterInputCounts {
  std::uint64_t accepted{0};                                       ///< poses accepted
  std::array<std::uint64_t, core::kMasterRejectCount> rejected{};  ///< by core::MasterReject
  std::uint64_t buttons{0};                                        ///< Joy messages taken
  std::uint64_t malformed{0};  ///< messages that could not be read (DDS error, bad Joy)
  std::uint64_t lost{0};       ///< poses the transport lost on the way (DDS sample-lost count)
};

/// What the receive thread hands the loop.
struct ReceivedMaster {
  core::MasterSample sample{};   ///< pose (and buttons) as accepted
  double receive_steady_s{0.0};  ///< when its pose was received (steady clock) [s]
  std::uint64_t pose_count{0};   ///< poses accepted so far
};

class DdsMasterSource final : public core::MasterSource {
 public:
  /// Creates the readers and starts the receive thread; throws std::runtime_error (DDS set-up).
  DdsMasterSource(Participant& participant, const core::MasterCheckParams& check);
  /// The same on a participant of its own (the daemon's master input).
  DdsMasterSource(const DdsOptions& options, const core::MasterCheckParams& check);
  ~DdsMasterSource() override;  ///< stops and joins the receive thread
  DdsMasterSource(const DdsMasterSource&) = delete;
  DdsMasterSource& operator=(const DdsMasterSource&) = delete;
  DdsMasterSource(DdsMasterSource&&) = delete;
  DdsMasterSource& operator=(DdsMasterSource&&) = delete;

  /// Loop thread. The newest accepted pose, stamped time_s minus its age since it was received,
  /// so a silent master ages and the controller's watchdog holds it; not valid before the first.
  void read(double time_s, core::MasterSample& sample) noexcept override;
  /// Loop thread: the jump check takes the mapping's live scales (on the receive thread).
  void rescale(double scale_position, double scale_rotation) noexcept override;

  /// Any thread: a snapshot of the counts.
  [[nodiscard]] MasterInputCounts counts() const noexcept;

 private:
  using Received = ReceivedMaster;
  DdsMasterSource(std::unique_ptr<Participant> own, const core::MasterCheckParams& check);
  struct Readers;

  void receive_main() noexcept;
  bool take_poses() noexcept;    // true when one was accepted (and published)
  bool take_buttons() noexcept;  // true when a Joy message changed the buttons
  void publish_counts() noexcept;

  std::unique_ptr<Participant> own_participant_;  // first: it outlives the readers
  core::MasterSampleCheck check_;
  std::unique_ptr<Readers> readers_;
  core::LatestValue<Received> mailbox_;
  core::LatestValue<core::MasterCheckScales> scales_;  // loop thread → receive thread
  // Receive-thread state.
  Received latest_{};
  std::uint64_t buttons_taken_{0};
  std::uint64_t malformed_{0};
  // Loop-thread state.
  Received taken_{};
  // Shared counts (relaxed: statistics).
  std::array<std::atomic<std::uint64_t>, core::kMasterRejectCount> rejected_{};
  std::atomic<std::uint64_t> accepted_{0};
  std::atomic<std::uint64_t> buttons_{0};
  std::atomic<std::uint64_t> malformed_count_{0};
  std::atomic<std::uint64_t> lost_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace teleop::io::dds
