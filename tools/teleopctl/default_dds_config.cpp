#include "default_dds_config.hpp"

#include <teleop/io/shipped_files.hpp>

namespace teleop::tools {

// The same file teleopd takes when a config leaves dds.config_file out: both ends of a command
// meet on one loopback configuration.
std::string default_dds_config() {
  return io::shipped_config(io::kDefaultDdsConfigName);
}

}  // namespace teleop::tools
