// Load-dependent play on the plant: with the encoder pressing at a constant force, joint 2's
// loaded play is b + β·|τ|; after a reversal the joint first holds for b (the narrow play),
// then follows at the narrow share w of the stroke until the wide play is crossed.

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "plant_fixture.hpp"

namespace teleop::hw::sim {
namespace {

using testing::asymmetric_arm;
using testing::ClosedLoop;
using testing::encoder_plant;
using testing::kDt;

constexpr double kNarrow_rad = 0.019;
constexpr double kBeta_rad_per_Nm = 1.2;
constexpr double kShare = 0.3;
// One servo goal tick in joint units (ratio 2) plus the sweep's own step: the motors move in
// whole ticks.
constexpr double kTickTol_rad = 2.0 * 3.14159265358979 / 4096.0 / 2.0 + 2e-4;
constexpr double kMoved_rad = 1e-6;  // the implicit solve's re-linearisation jitters below this
// Along the soft stretch joint 2 turns by 0.07 rad, its lever and so the load (and the wide
// play) change by a few per cent.
constexpr double kLeverDrift = 0.05;
// Scaled plants agree to rounding: the same arithmetic on λ-scaled operands.
constexpr double kDisplacementTol_m = 1e-9;
constexpr double kForceTol = 1e-9;

TEST(LoadDependentPlay, AfterAReversalJointTwoHoldsForBThenFollowsAtTheNarrowShare) {
  const auto m = asymmetric_arm();
  TendonSheathPlantParams p = encoder_plant(m);
  for (auto& t : p.tendons) {
    t.load_play_rad_per_Nm = kBeta_rad_per_Nm;
    t.narrow_play_share = kShare;
    t.deadband_rad = 0.0;
  }
  p.environment.stiffness_N_per_m = 0.0;  // a constant 1 N: the load, and so the wide play, hold
  p.environment.preload_N = 1.0;
  SimulatedRig rig(m, p);
  rig.motors().activate();
  MotorState s;
  rig.motors().read(s);
  const JointVector gamma0 = s.position_rad;
  const double ratio = p.transmission.ratio[1];
  // Up by 0.3 rad of joint input, then back down by 0.3 rad, slowly (0.05 rad/s).
  std::vector<double> u;
  std::vector<double> q;
  std::vector<double> load;
  const int n = static_cast<int>(12.0 / kDt);
  for (int k = 0; k < n; ++k) {
    const double t = k * kDt;
    const double stroke = t < 6.0 ? 0.05 * t : 0.3 - 0.05 * (t - 6.0);
    MotorCommand cmd;
    cmd.goal_position_rad = gamma0;
    cmd.goal_position_rad[1] += ratio * stroke;
    rig.motors().write(cmd);
    rig.step(kDt);
    u.push_back((rig.truth().motor_position_rad[1] - gamma0[1]) / ratio);
    q.push_back(rig.truth().q_rad[1]);
    load.push_back(rig.truth().joint_load_Nm[1]);
  }
  std::size_t top = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (u[i] > u[top]) top = i;
  }
  const double wide = kNarrow_rad + kBeta_rad_per_Nm * std::abs(load[top]);
  EXPECT_NEAR(rig.plant().joint(1).wide_backlash_rad(load[top]), wide, 1e-12);
  ASSERT_GT(wide, 2.0 * kNarrow_rad);  // the encoder's load at least doubles joint 2's play
  // Travelled back before the joint moved: the narrow play.
  std::size_t moved = top;
  while (moved < q.size() && q[moved] >= q[top] - kMoved_rad) ++moved;
  ASSERT_LT(moved, q.size());
  EXPECT_NEAR(u[top] - u[moved], kNarrow_rad, kTickTol_rad);
  // From there to the wide play's edge the joint follows at w; beyond, at the full stroke.
  auto q_at = [&](double back_rad) {
    std::size_t i = top;
    while (i < u.size() && u[i] > u[top] - back_rad) ++i;
    return q[i];
  };
  const double soft = kShare * (wide - kNarrow_rad);
  EXPECT_NEAR(q_at(kNarrow_rad) - q_at(wide), soft, kLeverDrift * soft + kTickTol_rad);
  EXPECT_NEAR(q_at(wide) - q_at(wide + 0.02), 0.02, kTickTol_rad);
}

// The force scale the tracking runs leave free: the cables' stiffness, the encoder's spring and
// its preload λ times, the load-dependent play 1/λ times, give the same tool motion through a
// whole cycle of the paper's sine (reversals, both plays, the dead band) and λ times the force.
TEST(LoadDependentPlay, ScalingStiffnessesAndPreloadByLambdaKeepsEveryDisplacement) {
  const auto m = asymmetric_arm();
  const auto run = [&](double lambda, std::vector<double>& measured, std::vector<double>& force) {
    TendonSheathPlantParams p = encoder_plant(m);
    p.environment.stiffness_N_per_m *= lambda;
    p.environment.preload_N *= lambda;
    for (auto& t : p.tendons) {
      t.stiffness_Nm_per_rad *= lambda;
      t.load_play_rad_per_Nm /= lambda;
    }
    ClosedLoop loop(m, p, testing::sine_controller(p));
    constexpr int kCycleTicks = 12600;  // 4π s at 1 kHz and a little
    for (int i = 0; i < kCycleTicks; ++i) {
      loop.tick();
      measured.push_back(loop.measured_m());
      force.push_back(loop.rig.truth().environment_force_N.norm());
    }
  };
  std::vector<double> x1;
  std::vector<double> f1;
  run(1.0, x1, f1);
  ASSERT_GT(*std::max_element(x1.begin(), x1.end()) - *std::min_element(x1.begin(), x1.end()),
            1e-3);  // the tool moved through the cycle
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> scale(2.0, 30.0);
  for (int trial = 0; trial < 3; ++trial) {
    const double lambda = scale(rng);
    std::vector<double> x;
    std::vector<double> f;
    run(lambda, x, f);
    ASSERT_EQ(x.size(), x1.size());
    double worst_m = 0.0;
    double worst_force = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      worst_m = std::max(worst_m, std::abs(x[i] - x1[i]));
      worst_force = std::max(worst_force, std::abs(f[i] - lambda * f1[i]) / (lambda * f1[i]));
    }
    EXPECT_LT(worst_m, kDisplacementTol_m) << lambda;
    EXPECT_LT(worst_force, kForceTol) << lambda;
  }
}

}  // namespace
}  // namespace teleop::hw::sim
