#pragma once
// The dds section: teleopd's DDS node (telemetry, diagnostics, operator commands and the DDS
// master input) and the Cyclone DDS configuration it runs on.

#include <cstdint>
#include <string>

#include <teleop/app/config/config_visitor.hpp>
#include <teleop/io/shipped_files.hpp>

namespace teleop::app {

/// The shipped Cyclone DDS configuration (loopback only): dds.config_file's default, found by
/// shipped_config() wherever teleopd is started.
inline constexpr const char* kDefaultDdsConfigName = io::kDefaultDdsConfigName;

/// dds: the DDS node.
struct DdsConfig {
  bool enabled{false};  ///< telemetry, diagnostics and commands over DDS (master.source: dds too)
  std::uint32_t domain{0};         ///< DDS domain id (ROS_DOMAIN_ID) [-]
  std::string config_file;         ///< Cyclone DDS XML ("" = the shipped kDefaultDdsConfigName)
  double telemetry_rate_hz{50.0};  ///< samples published per second [Hz]
};

void visit_dds(ConfigVisitor& v, DdsConfig& c);

}  // namespace teleop::app
