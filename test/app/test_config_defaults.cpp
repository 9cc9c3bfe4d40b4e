// One source of defaults: the config sections that keep a struct of their own take its defaults
// from the domain struct they feed, and docs/configuration.md's table is the code's.

#include <string>

#include <gtest/gtest.h>

#include <teleop/app/config/config.hpp>
#include <teleop/app/config/domain_params.hpp>
#include <teleop/app/runtime/teleop_tick.hpp>

#include "../support/doc_table.hpp"

namespace teleop::app {
namespace {

TEST(ConfigDefaults, ThePlantBuiltFromTheDefaultConfigIsThePlantsDefault) {
  const Config c;
  const hw::sim::TendonSheathPlantParams built = plant_params(
      c.hardware.plant, c.hardware.motors.sim.time_constant_s,
      c.hardware.motors.sim.max_velocity_rad_s, c.transmission, c.controller.home_q_rad);
  const hw::sim::TendonSheathPlantParams domain;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const hw::sim::ServoParams& s = built.servos[i];
    const hw::sim::ServoParams& d = domain.servos[i];
    EXPECT_EQ(s.time_constant_s, d.time_constant_s) << i;
    EXPECT_EQ(s.max_velocity_rad_s, d.max_velocity_rad_s) << i;
    EXPECT_EQ(s.max_acceleration_rad_s2, d.max_acceleration_rad_s2) << i;
    EXPECT_EQ(s.ticks_per_turn, d.ticks_per_turn) << i;
    const hw::sim::TendonSheathParams& t = built.tendons[i];
    const hw::sim::TendonSheathParams& e = domain.tendons[i];
    EXPECT_EQ(t.backlash_rad, e.backlash_rad) << i;
    EXPECT_EQ(t.slope, e.slope) << i;
    EXPECT_EQ(t.stiffness_Nm_per_rad, e.stiffness_Nm_per_rad) << i;
    EXPECT_EQ(t.deadband_rad, e.deadband_rad) << i;
    EXPECT_EQ(t.friction_coefficient, e.friction_coefficient) << i;
    EXPECT_EQ(t.reference_bend_angle_rad, e.reference_bend_angle_rad) << i;
    EXPECT_EQ(t.friction_backlash_share, e.friction_backlash_share) << i;
  }
  EXPECT_EQ(built.bend_angle_rad, domain.bend_angle_rad);
  EXPECT_EQ(built.transmission.ratio, domain.transmission.ratio);
  EXPECT_EQ(built.transmission.offset_rad, domain.transmission.offset_rad);
  EXPECT_EQ(built.initial_q_rad, domain.initial_q_rad);
  EXPECT_EQ(built.configuration_change.time_s, domain.configuration_change.time_s);  // never
  EXPECT_EQ(c.hardware.plant.configuration_change.bend_angle_rad,
            domain.configuration_change.bend_angle_rad);
}

TEST(ConfigDefaults, SectionsWithTheirOwnStructTakeTheDomainDefaults) {
  const Config c;
  const LoopOptions loop;
  EXPECT_EQ(c.loop.rate_hz, loop.rate_hz);
  EXPECT_EQ(c.loop.realtime, loop.realtime);
  EXPECT_EQ(c.loop.priority, loop.priority);
  EXPECT_EQ(c.loop.cpu, loop.cpu);
  const core::ControllerParams from_config = controller_params(c);
  const core::ControllerParams controller;
  EXPECT_EQ(from_config.home_q_rad, controller.home_q_rad);
  EXPECT_EQ(from_config.max_joint_step_rad, controller.max_joint_step_rad);
  EXPECT_EQ(from_config.reversal.profile_velocity_rad_s,
            controller.reversal.profile_velocity_rad_s);
  for (std::size_t i = 0; i < core::kCompensatedAxes; ++i) {
    const core::CompensatedAxis& a = from_config.compensation.axes[i];
    const core::CompensatedAxis& b = controller.compensation.axes[i];
    EXPECT_EQ(a.enabled, b.enabled) << i;
    EXPECT_EQ(a.direction, b.direction) << i;
    EXPECT_EQ(a.table.row_count, b.table.row_count) << i;
    EXPECT_EQ(a.table.at(0.0055), b.table.at(0.0055)) << i;
  }
  EXPECT_EQ(from_config.safety.force_limit_N, controller.safety.force_limit_N);
  EXPECT_EQ(from_config.ik_weights.joint_distance, controller.ik_weights.joint_distance);
  EXPECT_EQ(from_config.ik_weights.pose_error, controller.ik_weights.pose_error);
  const TickOptions tick;
  EXPECT_EQ(c.controller.autostart, tick.autostart);
  EXPECT_EQ(c.safety.max_consecutive_hw_errors, tick.max_consecutive_hw_errors);
  EXPECT_EQ(c.hardware.plant.tracking.motion_threshold_m, kDefaultMotionThreshold_m);
}

// The defaults are the first calibration (position mode, the uncompensated run alone); the
// dental experiments spell every tendon key out with the joint re-fit (docs/plant.md). What they
// share with the defaults are the assumed keys, which no figure was fitted to; the fitted ones
// are the same on every joint (one cable pair).
TEST(ConfigDefaults, TheExperimentsDifferFromTheTendonDefaultsOnlyInTheFittedKeys) {
  // append: GCC 12's false -Warray-bounds on `std::string(DIR) + "..."` (TELEOP_TEST_PCH).
  std::string experiment = TELEOP_SOURCE_DIR;
  experiment.append("/config/experiments/tracking-5mm.yaml");
  const LoadedConfig shipped = load_config(experiment);
  const hw::sim::TendonSheathParams defaults;
  EXPECT_EQ(shipped.config.hardware.plant.motor_loop.mode, hw::sim::ServoLoop::kVelocity);
  const hw::sim::TendonSheathParams& first = shipped.config.hardware.plant.tendons[0];
  for (const hw::sim::TendonSheathParams& t : shipped.config.hardware.plant.tendons) {
    EXPECT_EQ(t.slope, defaults.slope);
    EXPECT_EQ(t.friction_coefficient, defaults.friction_coefficient);
    EXPECT_EQ(t.reference_bend_angle_rad, defaults.reference_bend_angle_rad);
    EXPECT_EQ(t.friction_backlash_share, defaults.friction_backlash_share);
    EXPECT_EQ(t.stiction_Nm, defaults.stiction_Nm);
    EXPECT_EQ(t.backlash_rad, first.backlash_rad);
    EXPECT_EQ(t.stiffness_Nm_per_rad, first.stiffness_Nm_per_rad);
    EXPECT_EQ(t.load_play_rad_per_Nm, first.load_play_rad_per_Nm);
    EXPECT_EQ(t.narrow_play_share, first.narrow_play_share);
    EXPECT_EQ(t.deadband_rad, first.deadband_rad);
  }
  EXPECT_NE(first.deadband_rad, defaults.deadband_rad) << "the re-fit's slack (phase I)";
}

// A key added, renamed or given another default or range fails here until the table in
// docs/configuration.md is regenerated: the test writes the table it expects next to the test
// binaries.
TEST(ConfigReference, TheDocumentsTableIsTheGeneratedOne) {
  EXPECT_TRUE(test::doc_table_is_generated("docs/configuration.md", "| key |",
                                           config_reference_markdown(), "config_reference.md"));
}

}  // namespace
}  // namespace teleop::app
