#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <teleop/core/sender_clock.hpp>

namespace teleop::core {
namespace {

constexpr double kTol = 1e-9;  // sums of seconds-sized doubles

TEST(SenderClock, MapsOntoTheFastestDeliveryInTheWindow) {
  SenderClock clock;
  // Sender clock 1000 s behind; the first sample took 30 ms, the second 10 ms.
  EXPECT_NEAR(clock.to_receiver(1.000, 1001.030), 1001.030, kTol);  // the first defines it
  clock.observe(1.000, 1001.030);
  EXPECT_NEAR(clock.to_receiver(1.100, 1001.110), 1001.130, kTol);  // judged first: 20 ms early
  clock.observe(1.100, 1001.110);
  EXPECT_NEAR(clock.to_receiver(1.200, 1001.240), 1001.210, kTol);  // 30 ms later than the best
  // A sample stamped 5 s ahead maps 5 s into the future; not observed, it leaves the offset.
  EXPECT_NEAR(clock.to_receiver(6.300, 1001.310), 1006.310, kTol);
  EXPECT_NEAR(clock.to_receiver(1.300, 1001.310), 1001.310, kTol);
  EXPECT_TRUE(std::isnan(clock.to_receiver(std::numeric_limits<double>::quiet_NaN(), 1.0)));
  clock.reset();
  EXPECT_NEAR(clock.to_receiver(7.0, 1002.0), 1002.0, kTol);
}

// issue 18: one sample stamped 45 ms ahead lowered the offset for good (it rose at 200 ppm:
// about 4 minutes), so every sample 5 ms late was stale. Now it is forgotten with its window.
TEST(SenderClock, ASampleStampedAheadIsForgottenAfterTheWindow) {
  SenderClock clock;  // 1 s
  double t = 100.0;   // receive time; the sender's clock is 100 s behind, delivery 1 ms
  for (; t < 101.0; t += 0.004) clock.observe(t - 100.0 - 0.001, t);
  clock.observe(t - 100.0 + 0.045, t);  // stamped 45 ms ahead of its true time
  t += 0.004;
  // A sample 10 ms late: 55 ms old against the glitch, beyond a 50 ms max age.
  EXPECT_NEAR(t - clock.to_receiver(t - 100.0 - 0.010, t), 0.055, kTol);
  for (const double end = t + kSenderClockWindow; t < end; t += 0.004) {
    clock.observe(t - 100.0 - 0.001, t);
  }
  EXPECT_NEAR(t - clock.to_receiver(t - 100.0 - 0.010, t), 0.009, kTol);  // 9 ms later than best
}

// issue 18: a first sample that came 60 ms late set the offset, and every later one looked 60 ms
// ahead (future), was refused, and never moved it: the session was locked out. A run of them
// re-bases the clock.
TEST(SenderClock, ARunOfFutureSamplesRebasesTheClock) {
  SenderClock clock;
  clock.observe(0.0, 10.060);  // the first, 60 ms late; the true delivery is ~0
  EXPECT_NEAR(10.104 - clock.to_receiver(0.1, 10.104), -0.056, kTol);  // 56 ms "ahead"
  EXPECT_FALSE(clock.refused_future(0.1, 10.104));
  EXPECT_FALSE(clock.refused_future(0.104, 10.108));  // one or two alone: a glitch
  EXPECT_TRUE(clock.refused_future(0.108, 10.112));   // the third in a row: the offset was wrong
  EXPECT_NEAR(10.117 - clock.to_receiver(0.112, 10.117), 0.001, kTol);
  // Observed samples between future ones end the run: a glitch now and then re-bases nothing.
  for (int i = 0; i < 10; ++i) {
    EXPECT_FALSE(clock.refused_future(1.0, 10.2));
    clock.observe(0.2 + 0.001 * i, 10.2 + 0.001 * i);
  }
}

// Property: a sender whose clock runs 200 ppm slow, with random delivery delays of 0-20 ms,
// maps every sample's age within the delay spread (the window follows the drift).
TEST(SenderClock, PropertyFollowsADriftingSenderWithinTheDelaySpread) {
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> delay(0.0, 0.020);
  SenderClock clock;
  constexpr double kSlow = 1.0 - 200e-6;
  for (int i = 0; i < 100000; ++i) {
    const double receive_truth = 0.01 * i;  // 1000 s at 100 Hz
    const double stamp = 50.0 + kSlow * receive_truth;
    const double receive = receive_truth + delay(rng);
    const double age = receive - clock.to_receiver(stamp, receive);
    ASSERT_GT(age, -0.020) << i;
    ASSERT_LT(age, 0.020 + 0.001) << i;  // the window's drift: 200 ppm of 1 s
    clock.observe(stamp, receive);
  }
}

}  // namespace
}  // namespace teleop::core
