// Phase II read as the dental paper reads it: a synthetic rising half with a known dead zone and
// a known slope after it gives both back; degenerate input gives NaN, never a made-up slope.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <teleop/app/report/phase2_linear_fit.hpp>

namespace teleop::app {
namespace {

// One bin of desired (2A / kPhase2Bins): the dead zone's end is found to a bin.
double bin_width(double amplitude_m) {
  return 2.0 * amplitude_m / static_cast<double>(kPhase2Bins);
}

// Rising halves of a sine (−A → A), the measured flat up to the dead zone's end d0 and rising
// at `slope` after it, with seeded Gaussian noise; falling halves run back at a third of it.
void feed_loop(Phase2LinearFit& fit, double amplitude, double d0, double slope, double noise,
               std::mt19937_64& rng, int cycles = 4) {
  std::normal_distribution<double> jitter(0.0, noise);
  constexpr int kSamplesPerHalf = 3000;
  for (int c = 0; c < cycles; ++c) {
    double previous = -amplitude;
    for (int k = 0; k <= 2 * kSamplesPerHalf; ++k) {
      const double phase = std::numbers::pi * k / kSamplesPerHalf;  // 0 … 2π
      const double d = -amplitude * std::cos(phase);
      const bool rising = d > previous;
      const double m = rising ? slope * std::max(0.0, d - d0) : slope / 3.0 * (d + amplitude);
      fit.add(d, m + jitter(rng), rising);
      previous = d;
    }
  }
}

TEST(Phase2LinearFit, ASyntheticLoopGivesBackItsDeadZoneAndSlope) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const double amplitude = 2e-3 + 8e-3 * unit(rng);         // [m]
    const double d0 = amplitude * (-0.9 + 0.85 * unit(rng));  // dead zone ends in −0.9A … −0.05A
    const double slope = 0.2 + 2.0 * unit(rng);               // after it
    const double noise = 2e-6 * unit(rng);                    // [m]
    Phase2LinearFit fit(amplitude);
    feed_loop(fit, amplitude, d0, slope, noise, rng);
    const Phase2LinearSegment s = fit.compute();
    // The segment starts in the bin holding d0 or the next (that bin is part flat, part rising,
    // so its local slope may still read as flat): the fit then sees only the straight part.
    EXPECT_GE(s.start_m, d0 - bin_width(amplitude)) << trial;
    EXPECT_LE(s.start_m, d0 + bin_width(amplitude)) << trial;
    // Within 3 %: at worst the fit includes one bin that is partly flat.
    EXPECT_NEAR(s.slope, slope, 0.03 * slope) << trial;
    EXPECT_GT(s.samples, 0U) << trial;
  }
}

// No dead zone at all: the segment is the whole rising half, and the slope is exact.
// The paper's phase V: the measured holds from the bottom past the zero crossing ("the input
// signal changes its sign while the end-effector holds still"), more than half the rising stroke.
// The flat bins must not make the reference slope flat: the search stops at the zero, so the
// segment starts there and the fit takes in the flat stretch beyond it (a lower slope, never NaN).
TEST(Phase2LinearFit, ADeadZoneLongerThanHalfTheStrokeStillGivesASlope) {
  std::mt19937_64 rng(20261223);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const double amplitude = 2e-3 + 8e-3 * unit(rng);
    const double d0 = amplitude * 0.4 * unit(rng);  // the dead zone ends in 0 … 0.4A
    const double slope = 0.2 + 2.0 * unit(rng);
    Phase2LinearFit fit(amplitude);
    feed_loop(fit, amplitude, d0, slope, 1e-7, rng);
    const Phase2LinearSegment s = fit.compute();
    ASSERT_TRUE(std::isfinite(s.slope)) << trial;
    EXPECT_NEAR(s.start_m, 0.0, 1.01 * bin_width(amplitude)) << trial;  // the zero's bin
    // The least-squares line through flat-then-rising data is shallower than the rising part,
    // and at d0 ≤ 0.4A keeps more than half of it.
    EXPECT_LT(s.slope, slope) << trial;
    EXPECT_GT(s.slope, 0.5 * slope) << trial;
  }
}

TEST(Phase2LinearFit, ALineWithoutDeadZoneIsFitWhole) {
  std::mt19937_64 rng(7);
  Phase2LinearFit fit(5e-3);
  feed_loop(fit, 5e-3, -5e-3, 1.93, 0.0, rng);
  const Phase2LinearSegment s = fit.compute();
  EXPECT_DOUBLE_EQ(s.start_m, -5e-3);
  EXPECT_NEAR(s.slope, 1.93, 1e-9);
}

TEST(Phase2LinearFit, DegenerateInputGivesNaNNotASlope) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const auto is_nan = [](const Phase2LinearSegment& s) {
    return std::isnan(s.slope) && std::isnan(s.start_m) && s.samples == 0;
  };
  EXPECT_TRUE(is_nan(Phase2LinearFit(5e-3).compute()));  // nothing added
  Phase2LinearFit no_amplitude(0.0);
  for (int k = 0; k < 100; ++k) no_amplitude.add(1e-5 * k, 1e-5 * k, true);
  EXPECT_TRUE(is_nan(no_amplitude.compute()));
  Phase2LinearFit still(5e-3);  // a tool that never moves: the median slope is 0
  for (int k = 0; k < 1000; ++k) still.add(-5e-3 + 1e-5 * k, 0.0, true);
  EXPECT_TRUE(is_nan(still.compute()));
  Phase2LinearFit falling(5e-3);  // only falling samples: no rising half
  for (int k = 0; k < 1000; ++k) falling.add(5e-3 - 1e-5 * k, 1e-5 * k, false);
  EXPECT_TRUE(is_nan(falling.compute()));
  Phase2LinearFit one_bin(5e-3);  // every sample in one bin: no local slope
  for (int k = 0; k < 100; ++k) one_bin.add(1e-6 * k, 1e-6 * k, true);
  EXPECT_TRUE(is_nan(one_bin.compute()));
  Phase2LinearFit junk(5e-3);  // non-finite and out-of-range samples are dropped
  for (int k = 0; k < 100; ++k) {
    junk.add(kNaN, 1.0, true);
    junk.add(1.0, kNaN, true);
    junk.add(std::numeric_limits<double>::infinity(), 0.0, true);
    junk.add(6e-3, 1e-3, true);
  }
  EXPECT_TRUE(is_nan(junk.compute()));
}

}  // namespace
}  // namespace teleop::app
