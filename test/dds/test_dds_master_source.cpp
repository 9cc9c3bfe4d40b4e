// DdsMasterSource against a publisher on the same domain: good poses reach read(), every kind
// of bad one is refused and counted by reason, the buttons carry the clutch, and a publisher
// that goes away and comes back is followed again.

#include <cmath>
#include <limits>
#include <memory>

#include <gtest/gtest.h>

#include <teleop/io/dds/dds_master_source.hpp>

#include "dds_peer.hpp"

namespace teleop::test {
namespace {

using core::MasterReject;

core::MasterCheckParams check_params() {
  core::MasterCheckParams p;
  p.max_age_s = 0.5;  // a loaded CI machine may deliver late; stale is tested far beyond this
  return p;
}

class DdsMasterSourceTest : public ::testing::Test {
 protected:
  io::dds::Participant participant{test_options()};
  io::dds::DdsMasterSource source{participant, check_params()};

  std::uint64_t rejected(MasterReject r) const {
    return source.counts().rejected[static_cast<std::size_t>(r)];
  }
  // Reads until the sample's position is p (the newest accepted), within the timeout.
  bool reads_position(double x) {
    return wait_until([&] {
      core::MasterSample s;
      source.read(1.0, s);
      return s.valid && std::abs(s.pose.translation().x() - x) < 1e-12;
    });
  }
};

TEST_F(DdsMasterSourceTest, NothingIsValidBeforeTheFirstPose) {
  core::MasterSample s;
  s.valid = true;
  source.read(1.0, s);
  EXPECT_FALSE(s.valid);
}

TEST_F(DdsMasterSourceTest, AcceptedPoseReachesReadWithItsAgeOnTheLoopClock) {
  io::dds::Participant peer_participant(test_options());
  MasterPeer peer(peer_participant);
  ASSERT_TRUE(wait_until([&] { return peer.matched(); }));
  peer.pose({0.01, 0.02, 0.03}, {0.0, 0.0, std::sin(0.05), std::cos(0.05)}, wall_now_s());
  ASSERT_TRUE(reads_position(0.01));
  core::MasterSample s;
  source.read(5.0, s);
  EXPECT_DOUBLE_EQ(s.pose.translation().y(), 0.02);
  EXPECT_DOUBLE_EQ(s.pose.translation().z(), 0.03);
  EXPECT_NEAR(Eigen::AngleAxisd(s.pose.linear()).angle(), 0.1, 1e-9);
  EXPECT_LE(s.stamp_s, 5.0);  // stamped by its age: never in the loop's future
  EXPECT_EQ(source.counts().accepted, 1U);
}

TEST_F(DdsMasterSourceTest, EveryKindOfBadPoseIsRefusedAndCountedByReason) {
  io::dds::Participant peer_participant(test_options());
  MasterPeer peer(peer_participant);
  ASSERT_TRUE(wait_until([&] { return peer.matched(); }));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double now = wall_now_s();
  peer.pose({0.0, 0.0, 0.0}, {0, 0, 0, 1}, now);  // the reference for order and jumps
  ASSERT_TRUE(reads_position(0.0));
  // One at a time, each judged before the next is sent.
  const auto judged = [&](MasterReject r) { return wait_until([&] { return rejected(r) == 1U; }); };
  peer.pose({nan, 0.0, 0.0}, {0, 0, 0, 1}, now + 0.001);
  ASSERT_TRUE(judged(MasterReject::kNonFinite));
  peer.pose({0.0, 0.0, 0.0}, {0, 0, 0, 2.0}, now + 0.002);
  ASSERT_TRUE(judged(MasterReject::kNonUnitQuaternion));
  peer.pose({0.0, 0.0, 0.0}, {0, 0, 0, 1}, now - 60.0);
  ASSERT_TRUE(judged(MasterReject::kStale));
  peer.pose({0.0, 0.0, 0.0}, {0, 0, 0, 1}, now + 60.0);
  ASSERT_TRUE(judged(MasterReject::kFuture));
  const double fresh = wall_now_s();  // a good one, then one stamped before it
  peer.pose({0.0, 0.0, 0.0}, {0, 0, 0, 1}, fresh);
  ASSERT_TRUE(wait_until([&] { return source.counts().accepted == 2U; }));
  peer.pose({0.0, 0.0, 0.0}, {0, 0, 0, 1}, fresh - 0.001);
  ASSERT_TRUE(judged(MasterReject::kOutOfOrder));
  peer.pose({10.0, 0.0, 0.0}, {0, 0, 0, 1}, wall_now_s());  // 10 m at once
  ASSERT_TRUE(judged(MasterReject::kJump));
  EXPECT_EQ(rejected(MasterReject::kNonFinite), 1U);
  EXPECT_EQ(rejected(MasterReject::kNonUnitQuaternion), 1U);
  EXPECT_EQ(rejected(MasterReject::kStale), 1U);
  EXPECT_EQ(rejected(MasterReject::kFuture), 1U);
  EXPECT_EQ(rejected(MasterReject::kOutOfOrder), 1U);
  EXPECT_EQ(rejected(MasterReject::kJump), 1U);
  EXPECT_EQ(source.counts().accepted, 2U);
  core::MasterSample s;
  source.read(1.0, s);
  EXPECT_TRUE(s.pose.translation().allFinite());
  EXPECT_DOUBLE_EQ(s.pose.translation().x(), 0.0);  // nothing refused reached read()
}

TEST_F(DdsMasterSourceTest, ButtonsCarryTheClutchAndEnableAndAnEmptyJoyIsMalformed) {
  io::dds::Participant peer_participant(test_options());
  MasterPeer peer(peer_participant);
  ASSERT_TRUE(wait_until([&] { return peer.matched(); }));
  peer.pose_now({0.0, 0.0, 0.0});
  ASSERT_TRUE(reads_position(0.0));
  core::MasterSample before;
  source.read(1.0, before);
  EXPECT_FALSE(before.enabled);  // no Joy heard yet: the enable button is not pressed
  peer.buttons({1, 1, 0});
  ASSERT_TRUE(wait_until([&] {
    core::MasterSample s;
    source.read(1.0, s);
    return s.clutch && s.enabled && s.buttons == 0b011U;
  }));
  peer.buttons({});
  ASSERT_TRUE(wait_until([&] { return source.counts().malformed == 1U; }));
  peer.buttons({1, 0});
  ASSERT_TRUE(wait_until([&] {
    core::MasterSample s;
    source.read(1.0, s);
    return s.clutch && !s.enabled && s.buttons == 0b01U;
  }));
  EXPECT_EQ(source.counts().buttons, 2U);
}

TEST_F(DdsMasterSourceTest, APublisherThatGoesAwayAndComesBackIsFollowedAgain) {
  {
    io::dds::Participant peer_participant(test_options());
    MasterPeer peer(peer_participant);
    ASSERT_TRUE(wait_until([&] { return peer.matched(); }));
    peer.pose_now({0.001, 0.0, 0.0});
    ASSERT_TRUE(reads_position(0.001));
  }  // the master station's process ends
  // The sample ages: the controller's watchdog sees a silent master.
  core::MasterSample before;
  source.read(10.0, before);
  ASSERT_TRUE(wait_until([&] {
    core::MasterSample s;
    source.read(10.0, s);
    return 10.0 - s.stamp_s > 0.05;
  }));
  io::dds::Participant again(test_options());
  MasterPeer peer(again);
  ASSERT_TRUE(wait_until([&] { return peer.matched(); }));
  peer.pose_now({0.002, 0.0, 0.0});
  EXPECT_TRUE(reads_position(0.002));
  EXPECT_EQ(source.counts().accepted, 2U);
}

// mapping.scale_position set live reaches the jump check: a move that is legal at s_p = 1 is a
// jump at 10 (10× the slave motion), and legal again once the scale is back at 1.
TEST_F(DdsMasterSourceTest, ALiveScaleReachesTheJumpCheck) {
  io::dds::Participant peer_participant(test_options());
  MasterPeer peer(peer_participant);
  ASSERT_TRUE(wait_until([&] { return peer.matched(); }));
  const double now = wall_now_s();
  peer.pose({0.0, 0.0, 0.0}, {0, 0, 0, 1}, now);
  ASSERT_TRUE(reads_position(0.0));
  // 0.5 mm in 1 ms: the slave moves 0.5 mm a tick at s_p = 1, 5 mm at s_p = 10 (limit 2 mm).
  source.rescale(10.0, 1.0);
  peer.pose({0.0005, 0.0, 0.0}, {0, 0, 0, 1}, now + 0.001);
  ASSERT_TRUE(wait_until([&] { return rejected(MasterReject::kJump) == 1U; }));
  source.rescale(1.0, 1.0);
  peer.pose({0.0005, 0.0, 0.0}, {0, 0, 0, 1}, now + 0.002);
  EXPECT_TRUE(reads_position(0.0005));
  EXPECT_EQ(rejected(MasterReject::kJump), 1U);
}

}  // namespace
}  // namespace teleop::test
