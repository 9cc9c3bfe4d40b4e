// The fault matrix's master rows: a UDP master (master.source: udp) that goes silent, sends a
// NaN, jumps, floods, or has a second sender beside it, checked on what the motors received.

#include <limits>

#include "master_sender.hpp"
#include "row_fixture.hpp"

namespace teleop::e2e {
namespace {

// The sender's datagrams from teleopd's first logged tick for duration_s (past the run's end:
// the run ends with the master still sending, unless the row stops it).
RowRun udp_master(int port, double rate_hz, double duration_s, MasterScript script) {
  RowRun how;
  how.daemon = kTolerateSharedMachine;
  how.daemon.insert(how.daemon.end(), {"--set", "master.source=udp", "--set",
                                       "master.udp.port=" + std::to_string(port)});
  how.during = [=](Process&) { send_master(port, rate_hz, duration_s, script); };
  return how;
}

TEST_F(FaultMatrix, MasterStale) {
  const int port = free_udp_port();
  run({"22-master-stale", "master stale", "UDP master: a sine at 250 Hz for 1.5 s, then silence",
       Reaction::kMasterHold, ""},
      udp_master(port, 250.0, 1.5, [](double t, long) {
        return std::optional<MasterPose>({1, master_sine(t)});
      }));
}

TEST_F(FaultMatrix, MasterNaN) {
  const int port = free_udp_port();
  run({"23-master-nan", "master NaN", "UDP master: the sine, one datagram with x = NaN at 1 s",
       Reaction::kFollows, ""},
      udp_master(port, 250.0, 4.0, [](double t, long n) {
        MasterPose p{1, master_sine(t)};
        if (n == 250) p.position_m[0] = std::numeric_limits<double>::quiet_NaN();
        return std::optional<MasterPose>(p);
      }));
}

// As designed (docs/operation.md, test/e2e/test_master_jump.cpp): the jump's datagrams are
// refused, then the new position is followed at the joints' guarded speed, never beyond the
// step guard on the wire.
TEST_F(FaultMatrix, MasterJump) {
  const int port = free_udp_port();
  run({"24-master-jump", "master jump",
       "UDP master: the sine, then from 1 s 30 mm further along x and still", Reaction::kFollows,
       ""},
      udp_master(port, 250.0, 4.0, [](double t, long) {
        MasterPose p{1, master_sine(t)};
        if (t >= 1.0) p.position_m = {0.03 + master_sine(1.0)[0], 0.0, 0.0};
        return std::optional<MasterPose>(p);
      }));
}

TEST_F(FaultMatrix, MasterFlood) {
  const int port = free_udp_port();
  run({"25-master-flood", "master flood (10x the rate)", "UDP master: the sine at 2500 Hz",
       Reaction::kFollows, ""},
      udp_master(port, 2500.0, 4.0, [](double t, long) {
        return std::optional<MasterPose>({1, master_sine(t)});
      }));
}

TEST_F(FaultMatrix, TwoMastersAtOnce) {
  // Two bridges on one port, datagram by datagram: session 1 at the sine, session 2 10 mm away.
  // The arm must not be handed from one to the other: it follows neither of them, or only the
  // first, and never moves beyond the step guard.
  const int port = free_udp_port();
  run({"26-two-masters", "two masters at once",
       "UDP master: sessions 1 (the sine) and 2 (10 mm further along x) interleaved, 250 Hz each",
       Reaction::kFollows, ""},
      udp_master(port, 500.0, 4.0, [](double t, long n) {
        MasterPose p{1, master_sine(t)};
        if (n % 2 == 1) p = {2, {0.01 + master_sine(t)[0], 0.0, 0.0}};
        return std::optional<MasterPose>(p);
      }));
}

}  // namespace
}  // namespace teleop::e2e
