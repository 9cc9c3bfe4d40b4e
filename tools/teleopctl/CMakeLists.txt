# teleopctl: the operator's command-line client over DDS (commands, status, echo, a master).
# The DDS client library and what it stands on (io: the replay CSV teleopd reads too, the shipped
# Cyclone config; core): none of the daemon (no yaml-cpp, urdfdom, drivers).
add_executable(teleopctl main.cpp status.cpp master.cpp default_dds_config.cpp)
target_link_libraries(teleopctl PRIVATE teleop_dds_client teleop_io teleop_core CLI11::CLI11)
teleop_target_defaults(teleopctl)
