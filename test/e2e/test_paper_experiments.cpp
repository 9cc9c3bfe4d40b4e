// The dental paper's experiments, run as a user runs them: the shipped experiment configs
// through the built teleopd, scored by its own summary against the paper's figures.

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mini_json.hpp"
#include "run_teleopd.hpp"

namespace teleop::e2e {
namespace {

// Issue 20's goal for the uncompensated figures: within 15 % of the paper's. The plant re-fitted
// for the loops' shapes gives UNC_PEAK and UNC_DEAD (docs/plant.md).
constexpr double kCalibrationTolerance = 0.15;
// Dental paper, Sec. V-B: "averaging 4.18 mm" tracking error before compensation (read as the
// error at the desired trajectory's extremes), and 2.0449 mm of desired displacement needed to
// reverse the motion at the top of the stroke (phase III of Fig. 6(d)).
constexpr double kPaperPeakError_m = 4.18e-3;
constexpr double kPaperReversalDeadInput_m = 2.0449e-3;

TEST(PaperExperiments, UncompensatedTrackingReproducesFig6a) {
  const std::string dir = make_temp_dir();
  const std::string summary = dir + "/s.json";
  // Five cycles of the 0.5 rad/s sine (4π s each): the statistics use the four after the first.
  const RunResult r = run_teleopd(
      {"--config", std::string(TELEOP_SOURCE_DIR) + "/config/experiments/tracking-5mm.yaml",
       "--fast", "--duration", "63", "--summary-json", summary});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json s = parse_json(read_file(summary));
  std::filesystem::remove_all(dir);
  const Json& t = s["tracking"];
  // Four scored cycles of 4π s at 1 kHz: a top and a bottom each, a reversal at each top.
  EXPECT_EQ(t["extremes"].number, 8.0);
  EXPECT_EQ(t["reversals"].number, 4.0);
  // 63 s less the first cycle (4π s) and the 27 ticks the start spends homing from the plant's
  // quantised rest reading to the home pose.
  EXPECT_EQ(t["samples"].number, 50406.0);
  EXPECT_NEAR(t["peak_error_m"].number, kPaperPeakError_m,
              kCalibrationTolerance * kPaperPeakError_m);
  EXPECT_NEAR(t["reversal_dead_input_m"].number, kPaperReversalDeadInput_m,
              kCalibrationTolerance * kPaperReversalDeadInput_m);
  EXPECT_EQ(s["log"]["samples_dropped"].number, 0.0);
  // Fig. 6(d)'s shape (issue 20): phase V, the bottom's dead input, is the long one, "the input
  // signal changes its sign while the end-effector holds still": it runs past the zero. So the
  // last cycle's is still open when the run ends, and three of the four bottoms are scored.
  EXPECT_EQ(t["bottom_reversals"].number, 3.0);
  constexpr double kAmplitude_m = 5e-3;  // from the bottom at −A to past the zero
  EXPECT_GT(t["bottom_dead_input_m"].number, kAmplitude_m);
  // Fig. 6(a)'s "asymmetrical" line: once the arm moves, the slack lets the encoder's spring push
  // it back past where it started, so the uncompensated loop lies below its start.
  EXPECT_LT(t["stroke_min_m"].number, t["stroke_max_m"].number);
  EXPECT_LT(t["stroke_max_m"].number, 0.0);
}

// The shipped experiment's summary (each config sets its own run length).
Json run_experiment(const std::string& name, const std::string& expect_state = "following",
                    const std::vector<std::string>& sets = {}) {
  const std::string dir = make_temp_dir();
  const std::string summary = dir + "/s.json";
  std::vector<std::string> args{
      "--config", std::string(TELEOP_SOURCE_DIR) + "/config/experiments/" + name + ".yaml",
      "--fast", "--summary-json", summary};
  for (const std::string& s : sets) {
    args.emplace_back("--set");
    args.push_back(s);
  }
  const RunResult r = run_teleopd(args);
  EXPECT_EQ(r.exit_code, expect_state == "fault" ? 4 : 0) << name << ": " << r.err;
  const Json s = parse_json(read_file(summary));
  std::filesystem::remove_all(dir);
  EXPECT_EQ(s["state"].text, expect_state) << name;
  return s;
}

// Dental paper, Sec. V-B: compensated with Table II, 1.0 mm peak error and 0.2655 mm of dead
// input were left; the goals for the plant are 1.25 mm and 0.40 mm.
constexpr double kGoalDeadInput_m = 0.40e-3;
constexpr double kGoalPeakError_m = 1.25e-3;
// Fig. 6(e-g): one row serves every frequency at its amplitude: within 1.5× of the 5 mm run.
constexpr double kOtherRunsPeakRatio = 1.5;
// Fig. 6(g): the loops at 0.25 and 0.5 rad/s "differ a little": peak errors within 15 % of each
// other, not the same (the motor loop's lag is a larger phase at the faster sine).
constexpr double kFrequencyPeakShare = 0.15;

TEST(PaperExperiments, CompensationCutsTheErrorAndTheDeadInput) {
  const Json plain = run_experiment("tracking-5mm");
  const Json comp = run_experiment("tracking-5mm-comp");
  const double peak = comp["tracking"]["peak_error_m"].number;
  EXPECT_LE(peak, kGoalPeakError_m);
  EXPECT_LT(peak, plain["tracking"]["peak_error_m"].number);
  EXPECT_LE(comp["tracking"]["reversal_dead_input_m"].number, kGoalDeadInput_m);
  for (const char* other : {"tracking-6mm-comp", "tracking-5mm-slow-comp"}) {
    const Json o = run_experiment(other);
    EXPECT_LE(o["tracking"]["peak_error_m"].number, kOtherRunsPeakRatio * peak) << other;
    EXPECT_LE(o["tracking"]["reversal_dead_input_m"].number, kGoalDeadInput_m) << other;
    if (std::string(other) != "tracking-5mm-slow-comp") continue;
    const double slow = o["tracking"]["peak_error_m"].number;
    EXPECT_NE(slow, peak);
    EXPECT_NEAR(slow, peak, kFrequencyPeakShare * peak);
    EXPECT_LT(o["tracking"]["reversal_dead_input_m"].number,
              comp["tracking"]["reversal_dead_input_m"].number);
  }
}

// Fig. 6(d)'s and 7(e)'s shapes (issue 20), read from the linear encoder as the paper read them:
// phase V, the bottom's dead input, "does not bring obvious improvements" under Table II (at least
// half of the uncompensated one kept); the Table II stroke about as far each way (the shorter side
// at least 0.8 of the longer: the figure's "about ±4 mm"); phase II's linear segment after the
// dead zone within 25 % of the paper's slope (its fall as K falls: the next test).
constexpr double kPhaseVShareKept = 0.5;
constexpr double kStrokeSymmetry = 0.8;
constexpr double kSlopeTolerance = 0.25;

TEST(PaperExperiments, TheLoopsHaveThePapersShapes) {
  const Json plain = run_experiment("tracking-5mm");
  const Json comp = run_experiment("tracking-5mm-comp");
  const double bottom_plain = plain["tracking"]["bottom_dead_input_m"].number;
  EXPECT_GT(bottom_plain, kPaperReversalDeadInput_m) << "phase V is the long one";
  EXPECT_GE(comp["tracking"]["bottom_dead_input_m"].number, kPhaseVShareKept * bottom_plain);
  EXPECT_GE(comp["tracking"]["stroke_symmetry"].number, kStrokeSymmetry);
  EXPECT_LT(comp["tracking"]["stroke_min_m"].number, 0.0);
  EXPECT_GT(comp["tracking"]["stroke_max_m"].number, 0.0);
  // Fig. 7(e): the no-impedance slope from the compensated run scored as an impedance run with no
  // compliant axis (the same motion), and the three stable impedance runs.
  const std::vector<std::pair<Json, double>> slopes{
      {run_experiment("tracking-5mm-comp", "following",
                      {"impedance.enabled=true", "impedance.axes=[0,0,0,0,0,0]"}),
       1.9302},
      {run_experiment("impedance-d1-k1"), 1.5233},
      {run_experiment("impedance-d01-k1"), 1.4319},
      {run_experiment("impedance-d005-k05"), 0.7865}};
  for (const auto& [s, paper] : slopes) {
    EXPECT_NEAR(s["tracking"]["phase2_linear_slope"].number, paper, kSlopeTolerance * paper)
        << "the paper's " << paper;
  }
}

// The reversal boost (Sec. IV-A: the motors at their highest at a commutation until the cable
// is taken up), beside the same run with it off: the compensated experiments' motors run a
// finite normal profile (0.3 rad/s), which slows the take-up at each reversal; the boost takes
// the cable up at the highest. Measured (docs/compensation.md): dead input 0.0096 / 0.0310 mm
// (5 mm), 0.0103 / 0.0346 mm (6 mm), 0.0071 / 0.0152 mm (5 mm slow), boost on / off; the peak
// error at the extremes the same to the micrometre.
constexpr double kBoostDeadInputShare = 0.6;    // with the boost, at most 60 % of the dead input
constexpr double kBoostPeakTolerance_m = 1e-5;  // the extremes' error: not the boost's

// The boost raises the servo's profile velocity, which bounds the DYNAMIXEL's own position loop:
// it is tested on the plant of position mode (its calibration's play, 0.019 rad). In Fig. 3's
// velocity loop the speed the loop asks for stays below the normal profile, so the boost changes
// nothing there (docs/plant.md).
const std::vector<std::string> kPositionModePlant{
    "hardware.plant.motor_loop.mode=position",
    "hardware.plant.tendon.backlash_rad=[0.019,0.019,0.019,0.019,0.019,0.019]"};

std::vector<std::string> with(std::vector<std::string> sets, const std::string& more) {
  sets.push_back(more);
  return sets;
}

TEST(PaperExperiments, TheReversalBoostCutsTheDeadInputOfEveryCompensatedRun) {
  for (const char* name : {"tracking-5mm-comp", "tracking-6mm-comp", "tracking-5mm-slow-comp"}) {
    const Json on = run_experiment(name, "following", kPositionModePlant);
    const Json off = run_experiment(
        name, "following", with(kPositionModePlant, "compensation.reversal_boost.enabled=false"));
    const double dead_on = on["tracking"]["reversal_dead_input_m"].number;
    const double dead_off = off["tracking"]["reversal_dead_input_m"].number;
    EXPECT_GT(dead_off, 0.0) << name;
    EXPECT_LE(dead_on, kBoostDeadInputShare * dead_off) << name;
    EXPECT_NEAR(on["tracking"]["peak_error_m"].number, off["tracking"]["peak_error_m"].number,
                kBoostPeakTolerance_m)
        << name;
    EXPECT_EQ(on["tracking"]["reversals"].number, off["tracking"]["reversals"].number) << name;
    // The run says the boost acted: on motors 3 and 5 (the ones the z stroke drives), at least
    // once a reversal of X_s (two a cycle), each boost ending (fewer ticks than the run); off, no
    // section at all.
    ASSERT_TRUE(on.has("reversal_boost")) << name;
    const Json& boosts = on["reversal_boost"]["boosts"];
    const Json& ticks = on["reversal_boost"]["boosted_ticks"];
    for (const std::size_t motor : {std::size_t{2}, std::size_t{4}}) {
      EXPECT_GE(boosts.items[motor].number, 2.0 * on["tracking"]["reversals"].number) << name;
      EXPECT_LT(ticks.items[motor].number, 0.1 * on["ticks"].number) << name;
    }
    EXPECT_FALSE(off.has("reversal_boost")) << name;
  }
}

TEST(PaperExperiments, StableImpedanceRunsGetMoreCompliantAsKFalls) {
  const Json k1 = run_experiment("impedance-d1-k1");
  const Json k1_low_d = run_experiment("impedance-d01-k1");
  const Json k05 = run_experiment("impedance-d005-k05");
  for (const Json* s : {&k1, &k1_low_d, &k05}) {
    // Stable: the run ends in following, and the oscillation detector (on by default) never fired.
    EXPECT_EQ((*s)["state"].text, "following");
    EXPECT_EQ((*s)["faults"].items.size(), 0U);
    ASSERT_TRUE(s->has("compliance"));
    EXPECT_TRUE(std::isfinite((*s)["compliance"]["phase2_slope"].number));
    EXPECT_TRUE(std::isfinite((*s)["tracking"]["phase2_linear_slope"].number));
  }
  // Fig. 7(e) read as the paper reads it (the linear segment after the dead zone): the slope is
  // largest without impedance and smallest with the softest K, as the paper's 1.93 … 0.79.
  const Json none = run_experiment("tracking-5mm-comp");
  for (const Json* s : {&k1, &k1_low_d, &k05}) {
    EXPECT_LT((*s)["tracking"]["phase2_linear_slope"].number,
              none["tracking"]["phase2_linear_slope"].number);
  }
  // Fig. 7(f): more displacement per newton with K = 0.5 than with either K = 1 run.
  for (const Json* s : {&k1, &k1_low_d}) {
    EXPECT_GT(k05["compliance"]["displacement_per_force_m_per_n"].number,
              (*s)["compliance"]["displacement_per_force_m_per_n"].number);
    // Fig. 7(e): the phase-II slope falls as K falls, read on the linear segment (the fixed
    // window is reported beside it: on this plant it takes in K = 0.5's steep rise out of the
    // bottom's dead zone, 1.32 against 1.27 for D = 0.1, K = 1).
    EXPECT_LT(k05["tracking"]["phase2_linear_slope"].number,
              (*s)["tracking"]["phase2_linear_slope"].number);
  }
}

// Fig. 7(d): D = 0.1, K = 0.1 was unstable on the paper's arm. On the plant the loop stiffness
// (the arm pressing into the encoder) is above K = 100 N/m and the motors run Fig. 3's velocity
// loop (gain 2/s, 0.375 s of transport delay; the force reading only 5 ms old), so the loop
// crosses over with more than 180 degrees of lag: the run must end in the oscillation fault,
// before the force limit, while the K = 1000 and K = 500 runs (loop gain below one) stay stable.
TEST(PaperExperiments, TooCompliantImpedanceRunEndsInOscillationNotForceLimit) {
  const Json soft = run_experiment("impedance-d01-k01", "fault");
  ASSERT_TRUE(soft.has("faults"));
  ASSERT_EQ(soft["faults"].items.size(), 1U);
  EXPECT_NE(soft["faults"].items[0].text.find("oscillation"), std::string::npos)
      << soft["faults"].items[0].text;
  EXPECT_EQ(soft["faults"].items[0].text.find("force_limit"), std::string::npos);
}

}  // namespace
}  // namespace teleop::e2e
