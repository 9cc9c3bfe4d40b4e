# teleop-kin: FK, IK, Jacobian and workspace of a URDF from the command line (issue 3, item 4).
add_executable(teleop-kin main.cpp)
target_link_libraries(teleop-kin PRIVATE teleop_model teleop_core)
# The default model: the asymmetric configuration in this source tree (override with --urdf).
target_compile_definitions(teleop-kin PRIVATE
  TELEOP_DEFAULT_URDF="${TELEOP_SOURCE_DIR}/urdf/dental_asymmetric.urdf")
teleop_target_defaults(teleop-kin)
