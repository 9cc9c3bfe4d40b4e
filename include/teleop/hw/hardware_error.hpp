#pragma once
// Thrown only at set-up (configure/activate): a device that cannot be reached. The daemon maps
// it to exit code 3.

#include <stdexcept>
#include <string>

namespace teleop::hw {

class HardwareError : public std::runtime_error {
 public:
  explicit HardwareError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace teleop::hw
