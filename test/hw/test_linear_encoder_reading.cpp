// What the simulated linear encoder reads: its plunger follows the tool back to the end of its
// travel and holds there, so a tool retracted past it is not what the encoder reports.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "plant_fixture.hpp"

namespace teleop::hw::sim {
namespace {

using testing::asymmetric_arm;
using testing::encoder_plant;
using testing::kDt;

EnvironmentParams encoder(double preload_N, double stiffness_N_per_m) {
  EnvironmentParams p;
  p.kind = EnvironmentKind::kLinearEncoder;
  p.base_axis = -Eigen::Vector3d::UnitZ();
  p.preload_N = preload_N;
  p.stiffness_N_per_m = stiffness_N_per_m;
  return p;
}

TEST(LinearEncoderReading, ThePlungerStopsWhereItsSpringIsRelaxed) {
  const Environment env(encoder(6.8, 1250.0));
  const double end_m = -6.8 / 1250.0;
  EXPECT_DOUBLE_EQ(env.reading_m(0.002), 0.002);
  EXPECT_DOUBLE_EQ(env.reading_m(end_m + 1e-6), end_m + 1e-6);
  EXPECT_DOUBLE_EQ(env.reading_m(end_m - 1e-6), end_m);
  EXPECT_DOUBLE_EQ(env.reading_m(-0.02), end_m);
  EXPECT_EQ(env.force_magnitude_N(-0.02), 0.0);  // the tool has left the plunger
}

TEST(LinearEncoderReading, SeededPropertiesOverEveryKind) {
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> depth(-0.03, 0.03);
  std::uniform_real_distribution<double> preload(0.0, 30.0);
  std::uniform_real_distribution<double> stiffness(1.0, 5000.0);
  for (int n = 0; n < 100000; ++n) {
    const double d = depth(rng);
    const Environment env(encoder(preload(rng), stiffness(rng)));
    const double r = env.reading_m(d);
    ASSERT_TRUE(std::isfinite(r));
    ASSERT_GE(r, d);  // the plunger can only be left behind, never ahead of the tool
    // Where the plunger is, the spring is never stretched past relaxed: in contact or at its end.
    ASSERT_GE(env.affine_force_N(r), -1e-9 * env.stiffness_N_per_m());
    if (env.force_magnitude_N(d) > 0.0) {
      ASSERT_EQ(r, d);  // touching: it reads the tool
    }
  }
  // A plate and free space have no plunger: the reading is the penetration itself.
  EnvironmentParams plate = encoder(10.0, 1000.0);
  plate.kind = EnvironmentKind::kStiffPlate;
  EXPECT_EQ(Environment(plate).reading_m(-0.02), -0.02);
  EXPECT_EQ(Environment(EnvironmentParams{}).reading_m(-0.02), -0.02);
  // A spring without a rate has no end to stop at.
  EXPECT_EQ(Environment(encoder(10.0, 0.0)).reading_m(-0.02), -0.02);
}

// The plant's truth: retract the tool past the plunger's end, then press back in.
TEST(LinearEncoderReading, ThePlantsEncoderHoldsAtItsEndWhileTheToolIsPastIt) {
  const auto m = asymmetric_arm();
  TendonSheathPlantParams p = encoder_plant(m);  // 0.5 N at contact, 100 N/m: the end 5 mm out
  const double end_m = -p.environment.preload_N / p.environment.stiffness_N_per_m;
  SimulatedRig rig(m, p);
  rig.motors().activate();
  MotorState s0;
  ASSERT_EQ(rig.motors().read(s0), HwResult::kOk);
  const Eigen::Vector3d n = p.environment.base_axis;
  // Penetrations from the contact point (the tool's rest before the preload stretched the cables).
  const auto tool_depth = [&] { return rig.truth().penetration_m; };
  const auto plunger_depth = [&] {
    return tool_depth() + n.dot(rig.truth().base_p_plunger_m - rig.truth().base_p_tool_m);
  };
  // Joint 5 carries the tool along the encoder's axis; find which way retracts it.
  const auto drive_joint5 = [&](double offset_rad, int ticks) {
    MotorCommand c;
    c.goal_position_rad = s0.position_rad;
    c.goal_position_rad[4] += offset_rad;
    for (int i = 0; i < ticks; ++i) {
      rig.motors().write(c);
      rig.step(kDt);
    }
  };
  const double at_rest = tool_depth();
  drive_joint5(0.05, 2000);
  const double retract = tool_depth() < at_rest ? 1.0 : -1.0;
  bool held = false;
  for (int k = 1; k <= 40 && !held; ++k) {
    drive_joint5(retract * 0.05 * k, 500);
    const double tool = tool_depth();
    const double plunger = plunger_depth();
    if (tool >= end_m) {
      EXPECT_NEAR(plunger, tool, 1e-12) << "in contact, the encoder reads the tool";
      continue;
    }
    EXPECT_NEAR(plunger, end_m, 1e-9) << "past the end, the plunger stays there";
    if (tool > end_m - 1e-3) continue;  // check the rest once the tool is well past it
    held = true;
    EXPECT_NEAR(plunger, end_m, 1e-9) << "the plunger stays at its end";
    EXPECT_EQ(rig.truth().environment_force_N, Eigen::Vector3d::Zero());
    // Off the axis the plunger is where the tool is: it only stops along n.
    const Eigen::Vector3d off = rig.truth().base_p_plunger_m - rig.truth().base_p_tool_m;
    EXPECT_NEAR(off.dot(n), end_m - tool, 1e-9);
    EXPECT_NEAR((off - off.dot(n) * n).norm(), 0.0, 1e-12);
  }
  ASSERT_TRUE(held) << "the tool never retracted 1 mm past the plunger's end";
  drive_joint5(0.0, 4000);  // back to the start: the tool presses the plunger in again
  EXPECT_GT(tool_depth(), end_m);
  EXPECT_NEAR(plunger_depth(), tool_depth(), 1e-12);
}

}  // namespace
}  // namespace teleop::hw::sim
