#pragma once
// The master station's side of rt/teleop/master_pose and rt/teleop/master_buttons (teleopctl
// master, a bridge from a haptic device): writes geometry_msgs/PoseStamped and sensor_msgs/Joy
// as DdsMasterSource reads them. Set-up-time code: it allocates; never on teleopd's loop thread.

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>

#include <teleop/io/dds/participant.hpp>

namespace teleop::io::dds {

class MasterPublisher {
 public:
  /// Throws std::runtime_error (DDS set-up).
  explicit MasterPublisher(Participant& participant);
  ~MasterPublisher();
  MasterPublisher(const MasterPublisher&) = delete;
  MasterPublisher& operator=(const MasterPublisher&) = delete;
  MasterPublisher(MasterPublisher&&) = delete;
  MasterPublisher& operator=(MasterPublisher&&) = delete;

  /// True once readers of both topics (a teleopd with master.source: dds) are matched.
  [[nodiscard]] bool matched() const noexcept;

  /// One pose: position [m], unit quaternion x y z w, stamped stamp_s (ROS time: seconds since
  /// the epoch on the wall clock, which teleopd's stale/future check compares against its own).
  /// Returns false on a DDS error.
  bool publish_pose(const std::array<double, 3>& position_m,
                    const std::array<double, 4>& quaternion_xyzw, double stamp_s) noexcept;

  /// The buttons as a Joy: buttons[i] = bit i of bits (bit 0 clutch, bit 1 enable), count of
  /// them (1..32). Returns false on a DDS error or a count out of range.
  bool publish_buttons(std::uint32_t bits, std::uint32_t count, double stamp_s) noexcept;

  /// Waits until the matched readers acknowledged the buttons written (reliable), at most
  /// timeout; false when they did not. Before exiting, so the last buttons are not lost.
  bool flush(std::chrono::milliseconds timeout) noexcept;

 private:
  struct Writers;
  std::unique_ptr<Writers> writers_;
};

}  // namespace teleop::io::dds
