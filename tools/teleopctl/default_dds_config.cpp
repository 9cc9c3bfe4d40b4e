#include "default_dds_config.hpp"

#include <teleop/app/config/config_dds.hpp>
#include <teleop/app/config/shipped_files.hpp>

namespace teleop::tools {

// The same file teleopd takes when a config leaves dds.config_file out: both ends of a command
// meet on one loopback configuration.
std::string default_dds_config() {
  return app::shipped_config(app::kDefaultDdsConfigName);
}

}  // namespace teleop::tools
