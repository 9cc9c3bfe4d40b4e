#include <array>
#include <cmath>
#include <string_view>
#include <utility>

#include <teleop/app/config/config_plant.hpp>

namespace teleop::app {

namespace {

inline constexpr std::array<std::pair<const char*, hw::sim::EnvironmentKind>, 3> kEnvironmentNames{
    {{"free_space", hw::sim::EnvironmentKind::kFreeSpace},
     {"linear_encoder", hw::sim::EnvironmentKind::kLinearEncoder},
     {"stiff_plate", hw::sim::EnvironmentKind::kStiffPlate}}};

inline constexpr std::array<std::pair<const char*, hw::sim::ServoLoop>, 2> kMotorLoopNames{
    {{"position", hw::sim::ServoLoop::kPosition}, {"velocity", hw::sim::ServoLoop::kVelocity}}};

void visit_motor_loop(ConfigVisitor& v, PlantMotorLoopConfig& c) {
  choice(v, "mode", c.mode, kMotorLoopNames,
         {.doc = "position (the servo's own loop, a first-order lag) or velocity (the loop "
                 "closed outside it: velocity = gain·(goal − reported), a transport delay later)"});
  v.number("velocity_gain_per_s", c.velocity_gain_per_s,
           {.unit = "1/s",
            .doc = "velocity mode: velocity commanded per rad of position error",
            .min = 0.0,
            .min_exclusive = true});
  v.number("delay_s", c.delay_s,
           {.unit = "s",
            .doc = "velocity mode: the loop's transport delay (read, compute, write)",
            .min = 0.0,
            .max = 2.0});
}

// One per-joint list key over one member of the six cable pairs' parameters.
void per_joint(ConfigVisitor& v, std::string_view key,
               std::array<hw::sim::TendonSheathParams, kJointCount>& tendons,
               double hw::sim::TendonSheathParams::*member, const Field& field) {
  std::array<double, kJointCount> values{};
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = tendons[i].*member;
  v.numbers(key, values, field);
  for (std::size_t i = 0; i < values.size(); ++i) tendons[i].*member = values[i];
}

void visit_tendon(ConfigVisitor& v, PlantConfig& c) {
  using P = hw::sim::TendonSheathParams;
  auto& t = c.tendons;
  per_joint(
      v, "backlash_rad", t, &P::backlash_rad,
      {.unit = "rad", .doc = "hysteresis width b at the reference bend, per joint", .min = 0.0});
  per_joint(v, "slope", t, &P::slope,
            {.doc = "backlash slope c, joint output per input in a stroke",
             .min = 0.0,
             .max = 2.0,
             .min_exclusive = true});
  per_joint(v, "stiffness_Nm_per_rad", t, &P::stiffness_Nm_per_rad,
            {.unit = "N·m/rad",
             .doc = "cable pair's stiffness k at the reference bend",
             .min = 0.0,
             .min_exclusive = true});
  per_joint(v, "deadband_rad", t, &P::deadband_rad,
            {.unit = "rad", .doc = "dead band w where pretension is too low", .min = 0.0});
  per_joint(v, "friction_coefficient", t, &P::friction_coefficient,
            {.doc = "tendon-sheath friction mu (capstan e^(mu phi))", .min = 0.0, .max = 2.0});
  per_joint(v, "reference_bend_angle_rad", t, &P::reference_bend_angle_rad,
            {.unit = "rad", .doc = "total sheath bend at which b and k hold", .min = 0.0});
  per_joint(
      v, "friction_backlash_share", t, &P::friction_backlash_share,
      {.doc = "share of b that is sheath friction (scales with the bend)", .min = 0.0, .max = 1.0});
  numbers(v, "bend_angle_rad", c.bend_angle_rad,
          {.unit = "rad", .doc = "total sheath bend at start", .min = 0.0});
  per_joint(v, "load_play_rad_per_Nm", t, &P::load_play_rad_per_Nm,
            {.unit = "rad/(N·m)",
             .doc = "growth of the wide play with the magnitude of the joint's load "
                    "(load-dependent play)",
             .min = 0.0});
  per_joint(v, "stiction_Nm", t, &P::stiction_Nm,
            {.unit = "N·m",
             .doc = "breakaway torque above the Coulomb friction at the joint: a joint at rest "
                    "holds until the cable pulls harder (free space only)",
             .min = 0.0});
  per_joint(v, "narrow_play_share", t, &P::narrow_play_share,
            {.doc = "share of the stiffness behind the narrow play b (1 = a single play)",
             .min = 0.0,
             .max = 1.0});
}

void visit_environment(ConfigVisitor& v, hw::sim::EnvironmentParams& c) {
  choice(
      v, "kind", c.kind, kEnvironmentNames,
      {.doc = "free_space, linear_encoder (its plunger follows the tool back to preload/stiffness "
              "out, then stops) or stiff_plate (when pressed)"});
  numbers(v, "axis", c.base_axis,
          {.doc = "push direction in base_link (normalised)", .normalise = true});
  v.number("stiffness_N_per_m", c.stiffness_N_per_m,
           {.unit = "N/m", .doc = "spring or plate stiffness", .min = 0.0});
  v.number("preload_N", c.preload_N,
           {.unit = "N", .doc = "encoder spring force at the contact point", .min = 0.0});
  v.number("contact_offset_m", c.contact_offset_m,
           {.unit = "m", .doc = "contact point along the axis from the tool's rest at start"});
}

void visit_ft_sensor(ConfigVisitor& v, hw::sim::FtSensorParams& c) {
  numbers(v, "bias", c.bias, {.unit = "N, N·m", .doc = "offset on Fx Fy Fz Tx Ty Tz"});
  numbers(v, "noise_stddev", c.noise_stddev,
          {.unit = "N, N·m", .doc = "Gaussian noise sigma per axis", .min = 0.0});
  numbers(v, "range", c.range,
          {.unit = "N, N·m",
           .doc = "saturation per axis (mini45 SI-290-10)",
           .min = 0.0,
           .min_exclusive = true});
  integer(v, "seed", c.seed, {.doc = "noise seed, any uint64: the same seed gives the same bits"});
  v.number("latency_s", c.latency_s,
           {.unit = "s",
            .doc = "age of the reading the controller gets (the sensor's path into the loop)",
            .min = 0.0,
            .max = 2.0});
}

}  // namespace

void visit_plant(ConfigVisitor& v, PlantConfig& c) {
  numbers(v, "initial_q_rad", c.initial_q_rad,
          {.unit = "rad",
           .doc = "joint angles the simulated arm rests at when the run starts",
           .absent = "the home pose `controller.home_q_rad`"});
  v.number("max_acceleration_rad_s2", c.max_acceleration_rad_s2,
           {.unit = "rad/s^2",
            .doc = "motors' highest acceleration",
            .min = 0.0,
            .min_exclusive = true});
  v.section("motor_loop", [&](ConfigVisitor& s) { visit_motor_loop(s, c.motor_loop); });
  v.section("tendon", [&](ConfigVisitor& s) { visit_tendon(s, c); });
  v.section("configuration_change", [&](ConfigVisitor& s) {
    s.boolean("enabled", c.configuration_change.enabled,
              {.doc = "change the sheaths' bend during the run"});
    s.number("time_s", c.configuration_change.time_s,
             {.unit = "s", .doc = "when the bend starts to change (plant time)", .min = 0.0});
    s.number("duration_s", c.configuration_change.duration_s,
             {.unit = "s",
              .doc = "how long the bend takes to go linearly to the new one (0: at once)",
              .min = 0.0});
    numbers(s, "bend_angle_rad", c.configuration_change.bend_angle_rad,
            {.unit = "rad", .doc = "total sheath bend after the change", .min = 0.0});
  });
  v.section("environment", [&](ConfigVisitor& s) { visit_environment(s, c.environment); });
  v.section("ft_sensor", [&](ConfigVisitor& s) { visit_ft_sensor(s, c.ft_sensor); });
  v.section("output_encoder", [&](ConfigVisitor& s) {
    s.boolean("enabled", c.output_encoder,
              {.doc = "the controller gets an output encoder (else it sees only the motors)"});
    s.boolean("joints", c.encoder.joints, {.doc = "encoders on the joints"});
    s.number("joint_ticks_per_turn", c.encoder.joint_ticks_per_turn,
             {.unit = "1/turn", .doc = "joint encoder resolution (counts per turn)", .min = 1.0});
    s.number("joint_noise_stddev_rad", c.encoder.joint_noise_stddev_rad,
             {.unit = "rad",
              .doc = "Gaussian noise sigma on the joint signal before it is counted",
              .min = 0.0});
    integer(s, "seed", c.encoder.seed,
            {.doc = "joint encoder noise seed: the same seed gives the same readings"});
    s.boolean("linear", c.encoder.linear, {.doc = "a linear encoder along the environment's axis"});
    s.number("linear_resolution_m", c.encoder.linear_resolution_m,
             {.unit = "m", .doc = "linear encoder resolution", .min = 0.0});
  });
  v.section("tracking", [&](ConfigVisitor& s) {
    s.boolean("enabled", c.tracking.enabled,
              {.doc = "score the run against the ground truth (summary section tracking)"});
    s.number("motion_threshold_m", c.tracking.motion_threshold_m,
             {.unit = "m",
              .doc = "how far the tool must move to count as moving",
              .min = 0.0,
              .min_exclusive = true});
    s.number("settle_s", c.tracking.settle_s,
             {.unit = "s",
              .doc = "master.space: joint: scored from this long after following began "
                     "(summary section joint_tracking)",
              .min = 0.0});
  });
}

}  // namespace teleop::app
