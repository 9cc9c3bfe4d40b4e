#pragma once
// What a hardware call returns inside the loop: a value, never an exception.

namespace teleop::hw {

enum class HwResult {
  kOk,           ///< the call did what it says
  kTimeout,      ///< no answer in time (counted; the previous state is kept)
  kCommError,    ///< a malformed or corrupt reply (dropped and counted)
  kDeviceError,  ///< the device reported a fault (e.g. a DYNAMIXEL hardware alert)
  kNotActive,    ///< called before activate() or after deactivate()
};

[[nodiscard]] constexpr const char* to_string(HwResult r) noexcept {
  switch (r) {
    case HwResult::kOk:
      return "ok";
    case HwResult::kTimeout:
      return "timeout";
    case HwResult::kCommError:
      return "comm_error";
    case HwResult::kDeviceError:
      return "device_error";
    case HwResult::kNotActive:
      return "not_active";
  }
  return "unknown";
}

}  // namespace teleop::hw
