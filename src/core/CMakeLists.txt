# core: the pure tick. Eigen and nothing else.
teleop_library(teleop_core SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp PUBLIC Eigen3::Eigen)
