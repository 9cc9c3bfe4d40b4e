// The fault matrix's DDS row: the operator's DDS master station (teleopctl master, a process of
// its own on the test's loopback domain) killed without a goodbye while teleopd follows it.

#include <chrono>
#include <csignal>
#include <string>
#include <thread>

#include "../dds/dds_peer.hpp"
#include "row_fixture.hpp"

namespace teleop::e2e {
namespace {

using test::loopback_config;
using test::teleopctl_args;
using test::teleopctl_path;
using test::test_domain;

// SIGKILL: the peer vanishes as a crashed station or a pulled cable does, its participant never
// saying goodbye; only the master's age can tell the daemon, which must hold, not fault.
TEST_F(FaultMatrix, DdsPeerVanishing) {
  RowRun how;
  how.daemon = kTolerateSharedMachine;
  how.daemon.insert(how.daemon.end(), {"--set", "master.source=dds", "--set",
                                       "dds.domain=" + std::to_string(test_domain()), "--set",
                                       "dds.config_file=" + loopback_config()});
  how.duration_s = 4.0;
  how.during = [](Process&) {
    Process station(teleopctl_args({"master", "--rate", "250", "--duration", "30"}, 5.0), {},
                    teleopctl_path());
    std::this_thread::sleep_for(std::chrono::milliseconds(2000));
    station.signal(SIGKILL);
    (void)station.wait(5.0);
  };
  run({"27-dds-peer-vanishing", "the DDS peer vanishing",
       "`teleopctl master` (DDS, the sine at 250 Hz) killed with SIGKILL about 2 s in",
       Reaction::kMasterHold, ""},
      how);
}

}  // namespace
}  // namespace teleop::e2e
