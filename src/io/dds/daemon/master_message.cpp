#include "master_message.hpp"

namespace teleop::io::dds::detail {

double from_ros_time(std::int32_t sec, std::uint32_t nanosec) noexcept {
  return static_cast<double>(sec) + static_cast<double>(nanosec) * 1e-9;
}

bool joy_button_bits(std::span<const std::int32_t> buttons, std::uint32_t& bits) noexcept {
  if (buttons.empty() || buttons.size() > kMaxJoyButtons) return false;
  std::uint32_t read = 0;
  for (std::size_t b = 0; b < buttons.size(); ++b) {
    if (buttons[b] != 0) read |= 1U << b;
  }
  bits = read;
  return true;
}

core::RawMasterSample raw_master_pose(std::int32_t sec, std::uint32_t nanosec,
                                      const std::array<double, 3>& position_m,
                                      const std::array<double, 4>& orientation_xyzw,
                                      const core::MasterSample& buttons) noexcept {
  core::RawMasterSample raw;
  raw.stamp_s = from_ros_time(sec, nanosec);
  raw.position_m = position_m;
  raw.quaternion_xyzw = orientation_xyzw;
  raw.clutch = buttons.clutch;
  raw.buttons = buttons.buttons;
  return raw;
}

}  // namespace teleop::io::dds::detail
