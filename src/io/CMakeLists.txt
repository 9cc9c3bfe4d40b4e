# io: telemetry log writer (and later DDS topics and the UDP master input).
teleop_library(teleop_io SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  PUBLIC teleop_core Threads::Threads)
