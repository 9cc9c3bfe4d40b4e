# teleopctl: the operator's command-line client over DDS (commands, status, echo, a master).
add_executable(teleopctl main.cpp status.cpp master.cpp default_dds_config.cpp)
# teleop_config for the replay CSV's reader: teleopctl master reads the file as teleopd does.
target_link_libraries(teleopctl PRIVATE teleop_dds teleop_config CLI11::CLI11)
# Its default Cyclone config is teleop_config's shipped_config() (src/app/CMakeLists.txt).
teleop_target_defaults(teleopctl)
