# app: typed config, the fixed-rate loop, the state machine, the daemon.
teleop_library(teleop_app SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/config/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/runtime/*.cpp
  PUBLIC teleop_core teleop_model teleop_hw teleop_io teleop_dds Threads::Threads
  PRIVATE yaml-cpp::yaml-cpp CLI11::CLI11)
target_compile_definitions(teleop_app PRIVATE TELEOP_VERSION="${PROJECT_VERSION}"
  # shipped_config(): the config folder beside the installed binary
  # (bin/../share/teleop/config), else the source tree's.
  TELEOP_CONFIG_INSTALL_SUBDIR="${TELEOP_INSTALL_DATADIR}/config"
  TELEOP_SOURCE_CONFIG_DIR="${TELEOP_SOURCE_DIR}/config")

# The daemon: main/teleopd.cpp only sequences the steps; everything else is in teleop_app.
add_executable(teleopd ${CMAKE_CURRENT_SOURCE_DIR}/main/teleopd.cpp)
target_link_libraries(teleopd PRIVATE teleop_app)
teleop_target_defaults(teleopd)
