#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <teleop/core/reference_signal.hpp>

namespace teleop::core {
namespace {

constexpr double kTol = 1e-12;  // closed-form values: only rounding error

ReferenceParams params_for(Waveform w) {
  ReferenceParams p;
  p.waveform = w;
  p.amplitude_m = 0.005;  // the dental paper's 5 mm sine
  p.angular_frequency_rad_s = 0.5;
  p.start_s = 1.0;
  return p;
}

TEST(ReferenceSignal, IsZeroBeforeStartAndForHold) {
  const ReferenceSignal sine(params_for(Waveform::kSine));
  EXPECT_EQ(sine.displacement_m(0.0), 0.0);
  EXPECT_EQ(sine.displacement_m(0.999), 0.0);
  const ReferenceSignal hold(params_for(Waveform::kHold));
  EXPECT_EQ(hold.displacement_m(123.0), 0.0);
}

TEST(ReferenceSignal, SineHitsItsGoldenValues) {
  const ReferenceSignal s(params_for(Waveform::kSine));
  const double quarter = (std::numbers::pi / 2.0) / 0.5;  // π/(2ω)
  EXPECT_NEAR(s.displacement_m(1.0), 0.0, kTol);
  EXPECT_NEAR(s.displacement_m(1.0 + quarter), 0.005, kTol);
  EXPECT_NEAR(s.displacement_m(1.0 + 3.0 * quarter), -0.005, kTol);
  EXPECT_NEAR(s.displacement_m(1.0 + 4.0 * quarter), 0.0, kTol);
}

TEST(ReferenceSignal, TriangleSharesTheSinesPeaksAndIsLinearBetween) {
  const ReferenceSignal tri(params_for(Waveform::kTriangle));
  const double quarter = (std::numbers::pi / 2.0) / 0.5;
  EXPECT_NEAR(tri.displacement_m(1.0 + quarter), 0.005, kTol);
  EXPECT_NEAR(tri.displacement_m(1.0 + 3.0 * quarter), -0.005, kTol);
  EXPECT_NEAR(tri.displacement_m(1.0 + 0.5 * quarter), 0.0025, 1e-9);
  EXPECT_NEAR(tri.displacement_m(1.0 + 2.5 * quarter), -0.0025, 1e-9);
}

TEST(ReferenceSignal, SquareTakesOnlyTheAmplitude) {
  const ReferenceSignal sq(params_for(Waveform::kSquare));
  for (double t = 1.0; t < 30.0; t += 0.0137) {
    EXPECT_EQ(std::abs(sq.displacement_m(t)), 0.005) << "t=" << t;
  }
  const double quarter = (std::numbers::pi / 2.0) / 0.5;
  EXPECT_EQ(sq.displacement_m(1.0 + quarter), 0.005);
  EXPECT_EQ(sq.displacement_m(1.0 + 3.0 * quarter), -0.005);
}

TEST(ReferenceSignal, StaysWithinItsAmplitude) {
  for (auto w : {Waveform::kSine, Waveform::kSquare, Waveform::kTriangle}) {
    const ReferenceSignal r(params_for(w));
    for (double t = 0.0; t < 60.0; t += 0.001) {
      const double d = r.displacement_m(t);
      ASSERT_TRUE(std::isfinite(d));
      ASSERT_LE(std::abs(d), 0.005 + kTol);
    }
  }
}

}  // namespace
}  // namespace teleop::core
