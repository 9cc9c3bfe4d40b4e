#pragma once
// The master's two DDS messages read into the core's terms, apart from Cyclone's generated types
// so that the reading can be tested and fuzzed without a participant (test/fuzz/master_sample).

#include <array>
#include <cstdint>
#include <span>

#include <teleop/core/master_sample_check.hpp>
#include <teleop/core/master_source.hpp>

namespace teleop::io::dds::detail {

/// The buttons a sensor_msgs/Joy may carry: the bits of MasterSample::buttons.
inline constexpr std::size_t kMaxJoyButtons = 32;

/// A ROS 2 builtin_interfaces/Time as seconds since the epoch.
[[nodiscard]] double from_ros_time(std::int32_t sec, std::uint32_t nanosec) noexcept;

/// A Joy's buttons as bits (buttons[i] != 0 sets bit i). False, bits untouched, without
/// buttons[0] (there is no clutch state to take) or with more buttons than bits.
[[nodiscard]] bool joy_button_bits(std::span<const std::int32_t> buttons,
                                   std::uint32_t& bits) noexcept;

/// A geometry_msgs/PoseStamped's fields as the raw sample the check judges; the clutch and the
/// buttons are the ones last taken from the Joy topic.
[[nodiscard]] core::RawMasterSample raw_master_pose(std::int32_t sec, std::uint32_t nanosec,
                                                    const std::array<double, 3>& position_m,
                                                    const std::array<double, 4>& orientation_xyzw,
                                                    const core::MasterSample& buttons) noexcept;

}  // namespace teleop::io::dds::detail
