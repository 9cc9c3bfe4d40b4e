// The shipped plant calibration against both of the dental paper's tracking runs: the
// uncompensated one (Fig. 6(a)) and the one with Eq. 8 and Table II's coefficients unchanged in
// front of the IK (Fig. 6(c), (e)–(g)), through the calibration harness (test support, not the
// product's compensator) and the daemon's own tracking statistics.

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include <teleop/app/config/config.hpp>
#include <teleop/app/config/config_plant.hpp>
#include <teleop/app/config/domain_params.hpp>
#include <teleop/model/urdf_loader.hpp>

#include "../support/compensated_tracking.hpp"

namespace teleop::app {
namespace {

// The paper's figures (Sec. V-A, V-B): uncompensated 4.18 mm peak error and 2.0449 mm of
// reversal dead input; compensated 1.0 mm and 0.2655 mm. The goals: the uncompensated within
// 15 %, the compensated at most 1.25 mm and 0.40 mm, and another row or frequency within 1.5×
// of the 5 mm figure.
constexpr double kPaperTolerance = 0.15;
constexpr double kUncompensatedPeak_m = 4.18e-3;
constexpr double kUncompensatedDeadInput_m = 2.0449e-3;
constexpr double kCompensatedPeakGoal_m = 1.25e-3;
constexpr double kCompensatedDeadInputGoal_m = 0.40e-3;
constexpr double kOtherRowFactor = 1.5;

class CompensatedTracking : public ::testing::Test {
 protected:
  void SetUp() override {
    const LoadedConfig loaded =
        load_config(std::string(TELEOP_SOURCE_DIR) + "/config/experiments/tracking-5mm.yaml");
    const Config& c = loaded.config;
    model_ = model::load_urdf(c.robot.urdf);
    plant_ = plant_params(c.hardware.plant, c.hardware.motors.sim.time_constant_s,
                          c.hardware.motors.sim.max_velocity_rad_s, c.transmission,
                          c.controller.home_q_rad);
  }
  core::KinematicModel model_;
  hw::sim::TendonSheathPlantParams plant_;
};

// The figures, for the calibration notes (docs/plant.md, its calibration).
void report(const char* name, const testing::TrackingResult& r) {
  std::printf(
      "%s: peak error %.3f mm, dead input %.3f mm, stroke %.2f … %.2f mm, "
      "forward slope %.2f\n",
      name, r.summary.peak_error_m * 1e3, r.summary.reversal_dead_input_m * 1e3,
      r.stroke_min_m * 1e3, r.stroke_max_m * 1e3, r.forward_slope);
}

TEST_F(CompensatedTracking, HarnessWithoutCompensationScoresAsTheDaemonCalibration) {
  const auto r = testing::run_tracking(model_, plant_, {});
  report("uncompensated 5 mm", r);
  EXPECT_NEAR(r.summary.peak_error_m, kUncompensatedPeak_m, kPaperTolerance * kUncompensatedPeak_m);
  EXPECT_NEAR(r.summary.reversal_dead_input_m, kUncompensatedDeadInput_m,
              kPaperTolerance * kUncompensatedDeadInput_m);
}

TEST_F(CompensatedTracking, TableIIUnchangedReachesThePapersCompensatedFigures) {
  testing::TrackingRun run;
  run.table = testing::kTableII5mm;
  const auto r = testing::run_tracking(model_, plant_, run);
  report("Table II 5 mm", r);
  EXPECT_LE(r.summary.peak_error_m, kCompensatedPeakGoal_m);
  EXPECT_LE(r.summary.reversal_dead_input_m, kCompensatedDeadInputGoal_m);
  EXPECT_GE(r.summary.extremes, 6);
  // The encoder stays in contact and both strokes lose: neither end overshoots by a millimetre.
  EXPECT_GT(r.stroke_min_m, -6e-3);
  EXPECT_LT(r.stroke_max_m, 5e-3);

  testing::TrackingRun six = run;
  six.amplitude_m = 0.006;
  six.table = testing::kTableII6mm;
  const auto r6 = testing::run_tracking(model_, plant_, six);
  report("Table II 6 mm", r6);
  EXPECT_LE(r6.summary.peak_error_m, kOtherRowFactor * r.summary.peak_error_m);

  testing::TrackingRun slow = run;
  slow.angular_frequency_rad_s = 0.25;
  slow.duration_s = 126.0;  // five cycles
  const auto rs = testing::run_tracking(model_, plant_, slow);
  report("Table II 5 mm at 0.25 rad/s", rs);
  EXPECT_LE(rs.summary.peak_error_m, kOtherRowFactor * r.summary.peak_error_m);
}

}  // namespace
}  // namespace teleop::app
