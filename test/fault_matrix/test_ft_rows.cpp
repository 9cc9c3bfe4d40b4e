// The fault matrix's F/T rows: Net F/T faults rig-sim injects on UDP loopback, checked on what
// the motors received.

#include "row_fixture.hpp"

namespace teleop::e2e {
namespace {

TEST_F(FaultMatrix, FtStreamStops) {
  run({"12-ft-stream-stops", "F/T stream stops", "rig-sim `stop-streaming:at=1.5`", Reaction::kHold,
       "ft_read: no record"},
      {.rig = {"--fault", "stop-streaming:at=1.5"}});
}

TEST_F(FaultMatrix, FtSaturation) {
  run({"13-ft-saturation", "F/T saturation", "rig-sim `status-bits:bits=0x00020000,at=1.5,for=0.5`",
       Reaction::kHold, "ft_status: status word saturation (0x00020000)"},
      {.rig = {"--fault", "status-bits:bits=0x00020000,at=1.5,for=0.5"},
       .daemon = kTolerateSharedMachine});
}

TEST_F(FaultMatrix, FtDuplicatedRecords) {
  run({"14-ft-duplicated", "duplicated F/T records", "rig-sim `duplicate-record:at=1.5,for=0.5`",
       Reaction::kFollows, ""},
      {.rig = {"--fault", "duplicate-record:at=1.5,for=0.5"}, .daemon = kTolerateSharedMachine});
}

TEST_F(FaultMatrix, FtReorderedRecords) {
  run({"15-ft-reordered", "reordered F/T records", "rig-sim `reorder-records:at=1.5,for=0.5`",
       Reaction::kFollows, ""},
      {.rig = {"--fault", "reorder-records:at=1.5,for=0.5"}, .daemon = kTolerateSharedMachine});
}

}  // namespace
}  // namespace teleop::e2e
