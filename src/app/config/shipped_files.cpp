#include <teleop/app/config/shipped_files.hpp>

namespace teleop::app {

std::string shipped_config(const std::string& name) {
  return io::shipped_config(name);
}

}  // namespace teleop::app
