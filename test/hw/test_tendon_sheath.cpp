#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <teleop/hw/sim/tendon_sheath.hpp>

namespace teleop::hw::sim {
namespace {

constexpr double kTol = 1e-12;  // [rad]

// Drives a triangle 0 → +A → −A → +A and returns the input the far end needs to reverse at
// the top: the loop's width along the input.
double measured_loop_width(TendonSheathJoint& joint, double amplitude, double du) {
  joint.reset(0.0);
  double u = 0.0;
  for (; u < amplitude; u += du) joint.drive(u);
  const double y_top = joint.drive(u);
  const double u_top = u;
  while (joint.drive(u) == y_top && u > -amplitude) u -= du;
  return u_top - u;
}

TEST(TendonSheath, BacklashLoopWidthEqualsTheConfiguredValue) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> width(0.005, 0.2);
  std::uniform_real_distribution<double> slope(0.3, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    TendonSheathParams p;
    p.backlash_rad = width(rng);
    p.slope = slope(rng);
    TendonSheathJoint joint(p);
    constexpr double kDu = 1e-5;  // input resolution of the sweep [rad]
    EXPECT_NEAR(measured_loop_width(joint, 0.5, kDu), p.backlash_rad, 2.0 * kDu) << trial;
    EXPECT_NEAR(joint.backlash_rad(), p.backlash_rad, kTol);
  }
}

TEST(TendonSheath, FollowsWithTheSlopeOutsideTheGap) {
  TendonSheathParams p;
  p.backlash_rad = 0.04;
  p.slope = 0.7;
  TendonSheathJoint joint(p);
  joint.reset(1.0);
  EXPECT_NEAR(joint.drive(1.0 + 0.019), 1.0, kTol);  // still in the centred gap: phase I
  EXPECT_NEAR(joint.drive(1.1), 1.0 + 0.7 * (0.1 - 0.02), kTol);
  EXPECT_NEAR(joint.drive(1.2), 1.0 + 0.7 * (0.2 - 0.02), kTol);
}

TEST(TendonSheath, BendAngleScalesBacklashAndStiffnessByTheCapstanLaw) {
  TendonSheathParams p;
  p.backlash_rad = 0.03;
  p.stiffness_Nm_per_rad = 2.0;
  p.friction_coefficient = 0.15;
  p.reference_bend_angle_rad = 3.0;
  p.friction_backlash_share = 0.75;
  TendonSheathJoint joint(p);
  joint.set_bend_angle(3.0);
  EXPECT_NEAR(joint.backlash_rad(), 0.03, kTol);
  EXPECT_NEAR(joint.stiffness_Nm_per_rad(), 2.0, kTol);
  joint.set_bend_angle(6.0);
  const double h = [](double x) { return (2.0 * std::cosh(x) - 2.0) / x; }(0.9) /
                   [](double x) { return (2.0 * std::cosh(x) - 2.0) / x; }(0.45);
  EXPECT_NEAR(joint.backlash_rad(), 0.03 * (0.25 + 0.75 * h), kTol);
  const double g = (std::exp(0.45) - 1.0) / 0.45 / ((std::exp(0.9) - 1.0) / 0.9);
  EXPECT_NEAR(joint.stiffness_Nm_per_rad(), 2.0 * g, kTol);
  // More bend: more friction to turn around, more stretch under the same load.
  EXPECT_GT(joint.backlash_rad(), 0.03);
  EXPECT_LT(joint.stiffness_Nm_per_rad(), 2.0);
}

TEST(TendonSheath, CapstanFactorsAreContinuousAtZero) {
  EXPECT_NEAR(capstan_stretch_factor(0.0), 1.0, kTol);
  EXPECT_NEAR(capstan_stretch_factor(1e-7), 1.0, 1e-7);
  EXPECT_NEAR(capstan_reversal_factor(1e-3), 1e-3, 1e-9);
  EXPECT_NEAR(capstan_reversal_factor(0.0), 0.0, kTol);
}

TEST(TendonSheath, DeadBandLetsTheUnloadedOutputStay) {
  TendonSheathParams p;
  p.backlash_rad = 0.0;
  p.deadband_rad = 0.01;
  TendonSheathJoint joint(p);
  joint.reset(0.0);
  joint.drive(0.004);
  EXPECT_NEAR(joint.unloaded_output_rad(0.0), 0.0, kTol);  // within ±w/2 of y: held
  joint.drive(0.008);
  EXPECT_NEAR(joint.unloaded_output_rad(0.0), 0.003, kTol);  // dragged by the taut tendon
  EXPECT_NEAR(joint.loaded_edge_rad(+1.0), 0.013, kTol);
  EXPECT_NEAR(joint.loaded_edge_rad(-1.0), 0.003, kTol);
}

}  // namespace
}  // namespace teleop::hw::sim
