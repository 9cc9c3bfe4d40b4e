// The six phases of the dental paper's Fig. 6(d) in the measured-versus-desired loop of the
// uncompensated tracking run on the plant.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "plant_fixture.hpp"

namespace teleop::hw::sim {
namespace {

// Phase of one sample: which way the desired goes and whether the tool follows.
//   I    desired rising from rest, tool still (slack at start)
//   II   desired rising, tool rising
//   III  desired falling after the top, tool still
//   IV   desired falling, tool falling
//   V    desired rising after the bottom, tool still
//   VI   desired rising, tool rising (as II)
std::string phase_sequence(const std::vector<double>& desired, const std::vector<double>& measured,
                           double still_ratio) {
  std::vector<std::string> phases;
  bool started = false;
  bool fallen = false;
  for (std::size_t i = 1; i < desired.size(); ++i) {
    const double dd = desired[i] - desired[i - 1];
    const double dm = measured[i] - measured[i - 1];
    if (dd == 0.0) continue;
    // The motors move in whole ticks, so "still" is judged against the desired's own motion.
    const bool still = std::abs(dm) < still_ratio * std::abs(dd);
    std::string p;
    if (dd > 0.0) p = still ? (started ? "V" : "I") : (fallen ? "VI" : "II");
    if (dd < 0.0) {
      p = still ? "III" : "IV";
      fallen = true;
    }
    if (!still) started = true;
    phases.push_back(p);
  }
  // A phase counts once it lasts two windows (a tick step can split one window).
  std::string seq;
  std::string last;
  for (std::size_t i = 0; i + 1 < phases.size(); ++i) {
    if (phases[i] != phases[i + 1] || phases[i] == last) continue;
    seq += (seq.empty() ? "" : " ") + phases[i];
    last = phases[i];
  }
  return seq;
}

TEST(TrackingPhases, SixPhasesOfFig6dAppear) {
  const auto m = testing::asymmetric_arm();
  const TendonSheathPlantParams p = testing::encoder_plant(m);
  testing::ClosedLoop loop(m, p, testing::sine_controller(p));
  std::vector<double> desired;
  std::vector<double> measured;
  const double period = 4.0 * 3.14159265358979;  // 2π/ω at 0.5 rad/s [s]
  const int n = static_cast<int>(1.6 * period / testing::kDt);
  for (int k = 0; k < n; ++k) {
    ASSERT_EQ(loop.tick(), core::Progress::kOk);
    if (k % 100 == 0) {  // 10 Hz windows
      desired.push_back(loop.out.reference_m);
      measured.push_back(loop.measured_m());
    }
  }
  // "Still": under 2 % of the desired's motion (the strokes follow at about 20 %).
  const std::string seq = phase_sequence(desired, measured, 0.02);
  // 1.6 cycles: the six phases, then the next top's III and IV.
  EXPECT_EQ(seq, "I II III IV V VI III IV") << seq;
}

}  // namespace
}  // namespace teleop::hw::sim
