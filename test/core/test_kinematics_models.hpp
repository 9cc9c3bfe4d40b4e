#pragma once
// Hand-built models with the lengths of Table I (the same numbers the URDFs carry), for tests
// of teleop_core that must not depend on the URDF loader.

#include <teleop/core/closed_form.hpp>
#include <teleop/core/kinematic_model.hpp>

namespace teleop::test {

inline void set_limits(core::KinematicModel& m) {
  const double deg = M_PI / 180.0;
  const double half_range_deg[] = {170.0, 90.0, 150.0, 270.0, 120.0, 270.0};
  for (std::size_t i = 0; i < 6; ++i) {
    m.limits[i] = {-half_range_deg[i] * deg, half_range_deg[i] * deg, 3.14, 1.0};
  }
}

/// Asymmetric configuration: drill l'6 perpendicular to the last axis, l'5 along it.
inline core::KinematicModel asymmetric_model() {
  core::KinematicModel m;
  m.l0_m = 0.100;
  m.l2_m = 0.0905;
  m.l3_m = 0.0775;
  m.l4_m = 0.0975;
  m.wrist_T_tool.translation() << 0.11839, 0.0, 0.07402;  // frame 6: x across, z along axis 6
  m.wrist_T_tool.linear() = core::closed_form::rot_y(M_PI / 2.0);  // tool z along the drill
  m.wrist_T_sensor.translation() << 0.0, 0.0, 0.030;
  set_limits(m);
  return m;
}

/// Symmetric configuration: no L-offset, the drill l6 along the last axis.
inline core::KinematicModel symmetric_model() {
  core::KinematicModel m;
  m.l0_m = 0.100;
  m.l3_m = 0.0535;
  m.l4_m = 0.0978;
  m.wrist_T_tool.translation() << 0.0, 0.0, 0.1784;
  set_limits(m);
  return m;
}

}  // namespace teleop::test
