# model: URDF → core::KinematicModel. urdfdom stays private: the public header does not leak it.
teleop_library(teleop_model SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  PUBLIC teleop_core PRIVATE PkgConfig::URDFDOM)
