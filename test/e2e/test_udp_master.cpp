// master.source: udp end to end: tools/udp-master (Debian's /usr/bin/python3) sends a sine to a
// real-time teleopd on 127.0.0.1; the slave follows it, every datagram is accounted for in the
// summary's "master" section, and when the sender stops the watchdog holds the arm.

#include <algorithm>
#include <arpa/inet.h>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include <teleop/core/controller_status.hpp>

#include "mini_json.hpp"
#include "output_checks.hpp"
#include "run_teleopd.hpp"
#include "telemetry_csv.hpp"
#include "udp_daemon.hpp"

namespace teleop::e2e {
namespace {

const std::string kSimConfig = std::string(TELEOP_SOURCE_DIR) + "/config/sim.yaml";
const std::string kSender = std::string(TELEOP_SOURCE_DIR) + "/tools/udp-master/udp-master";
// The sender's sine along x: slow (3.8 mm/s at most), so even a loop that stalls for tens of ms
// on a loaded machine does not step the joints past their velocity limit when it catches up
// with a master that moved in real time.
constexpr double kAmplitudeM = 0.003;
// The log's controller_status codes.
constexpr double kStale = core::ControllerStatus(core::Progress::kMasterStale).code();
constexpr double kOk = core::ControllerStatus(core::Progress::kOk).code();

double correlation(const Csv& csv, std::size_t a, std::size_t b, std::size_t from, std::size_t to) {
  double ma = 0.0, mb = 0.0;
  const double n = static_cast<double>(to - from);
  for (std::size_t i = from; i < to; ++i) {
    ma += csv.rows[i][a] / n;
    mb += csv.rows[i][b] / n;
  }
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t i = from; i < to; ++i) {
    sab += (csv.rows[i][a] - ma) * (csv.rows[i][b] - mb);
    saa += (csv.rows[i][a] - ma) * (csv.rows[i][a] - ma);
    sbb += (csv.rows[i][b] - mb) * (csv.rows[i][b] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

TEST(UdpMasterE2e, TheSlaveFollowsTheSenderAndHoldsWhenItStops) {
  const std::string dir = make_temp_dir();
  const std::string csv_path = dir + "/run.csv";
  const std::string port = std::to_string(free_udp_port());
  Process daemon({"--config", kSimConfig, "--duration", "0", "--set", "loop.realtime=off", "--set",
                  "master.source=udp", "--set", "master.udp.port=" + port, "--log", csv_path,
                  "--summary-json", dir + "/s.json"});
  ASSERT_TRUE(wait_for_first_row(csv_path));
  Process sender({kSender, "--port", port, "--amplitude", std::to_string(kAmplitudeM),
                  "--frequency", "0.2", "--duration", "3"},
                 {}, "/usr/bin/python3");
  const RunResult sent = sender.wait(60.0);
  ASSERT_EQ(sent.exit_code, 0) << sent.err;
  // Silence ten times the watchdog's 0.1 s (a pause, nothing timed is asserted), then stop.
  std::this_thread::sleep_for(std::chrono::seconds(1));
  daemon.signal(SIGTERM);
  const RunResult r = daemon.wait(30.0);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const Json s = parse_json(read_file(dir + "/s.json"));
  const Json& m = s["master"];
  EXPECT_EQ(m["source"].text, "udp");
  EXPECT_GT(m["datagrams"].number, 100.0);  // 3 s at 250 a second, whatever arrived
  EXPECT_EQ(m["accepted"].number + m["rejected"].number, m["datagrams"].number);
  EXPECT_EQ(m["rejected"].number, 0.0) << read_file(dir + "/s.json");
  EXPECT_EQ(m["sessions"].number, 1.0);

  const Csv csv = read_csv(csv_path);
  const std::size_t status = csv.column("controller_status");
  const std::size_t master_x = csv.column("master_x");
  const std::size_t target_x = csv.column("tool_target_x");
  const std::size_t true_x = csv.column("tool_true_x");
  // The run while the sender was sending: the rows with status ok.
  const auto first_ok = std::find_if(csv.rows.begin(), csv.rows.end(),
                                     [&](const auto& row) { return row[status] == kOk; });
  ASSERT_NE(first_ok, csv.rows.end());
  const auto from = static_cast<std::size_t>(first_ok - csv.rows.begin());
  std::size_t to = from;
  while (to < csv.rows.size() && csv.rows[to][status] == kOk) ++to;
  ASSERT_GT(to - from, 1000U) << "following ticks";
  EXPECT_GT(peak_to_peak(csv, master_x, from, to), 0.8 * kAmplitudeM);  // 0.6 of a cycle
  // The target moves with the master (identity registration, s_p = 1), the plant's tool too.
  EXPECT_GT(peak_to_peak(csv, target_x, from, to), 0.8 * kAmplitudeM);
  EXPECT_GT(correlation(csv, master_x, target_x, from, to), 0.99);
  EXPECT_GT(peak_to_peak(csv, true_x, from, to), 0.2 * kAmplitudeM);
  EXPECT_GT(correlation(csv, master_x, true_x, from, to), 0.8);
  // Then the sender stopped: the watchdog holds, and the motors' goals stand still to the end.
  // (SIGTERM's stopping rows follow; they are not the watchdog's.)
  ASSERT_LT(to, csv.rows.size());
  EXPECT_EQ(csv.rows[to][status], kStale);
  std::size_t end = to;
  while (end < csv.rows.size() && csv.rows[end][status] == kStale) ++end;
  EXPECT_GT(end - to, 500U) << "held ticks of the 1 s pause";
  for (int j = 1; j <= 6; ++j) {
    const std::size_t goal = csv.column("motor_goal_" + std::to_string(j));
    EXPECT_EQ(peak_to_peak(csv, goal, to + 1, end), 0.0) << j;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace teleop::e2e
