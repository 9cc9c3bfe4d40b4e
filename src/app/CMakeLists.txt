# app: typed config, the fixed-rate loop, the state machine, the daemon.
teleop_library(teleop_app SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  PUBLIC teleop_core teleop_model teleop_hw_sim teleop_io Threads::Threads
  PRIVATE yaml-cpp::yaml-cpp)
