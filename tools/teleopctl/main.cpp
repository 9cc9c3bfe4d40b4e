// teleopctl: talks to a running teleopd over DDS (rt/teleop/command, rt/teleop/command_result,
// rt/diagnostics and the telemetry topics), on the same domain and Cyclone DDS config.
// Exit codes: 0 accepted, 1 refused, 2 usage or DDS set-up, 3 no daemon answered in --timeout.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include <teleop/io/dds/client/command_client.hpp>
#include <teleop/io/dds/client/topic_echo.hpp>
#include <teleop/io/dds/participant.hpp>

#include "default_dds_config.hpp"
#include "master.hpp"
#include "status.hpp"

namespace {

using teleop::tools::kExitAccepted;
using teleop::tools::kExitRefused;
using teleop::tools::kExitUsage;
using teleop::tools::kNoAnswer;

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int /*signo*/) {
  g_stop.store(true);
}

struct Request {
  std::string command;  // wire name
  std::string key;
  std::string value;
};

int send(teleop::io::dds::Participant& participant, const Request& r,
         std::chrono::milliseconds timeout) {
  teleop::io::dds::CommandClient client(participant);
  const auto reply = client.request(r.command, r.key, r.value, timeout);
  if (!reply) {
    std::fprintf(stderr, "teleopctl: no daemon answered '%s' within %.3g s\n", r.command.c_str(),
                 std::chrono::duration<double>(timeout).count());
    return kNoAnswer;
  }
  std::printf("%s: %s\n", reply->accepted ? "accepted" : "refused", reply->message.c_str());
  if (!reply->value.empty()) std::printf("value: %s\n", reply->value.c_str());
  return reply->accepted ? kExitAccepted : kExitRefused;
}

int echo(teleop::io::dds::Participant& participant, const std::string& topic, int count,
         std::chrono::milliseconds timeout) {
  teleop::io::dds::TopicEcho reader(participant, topic);
  std::fprintf(stderr, "teleopctl: %s [%s]\n", topic.c_str(), reader.type_name().c_str());
  int printed = 0;
  while (!g_stop.load() && (count <= 0 || printed < count)) {
    const auto lines = reader.take(timeout);
    if (lines.empty() && printed == 0 && count > 0) {
      std::fprintf(stderr, "teleopctl: nothing on %s within %.3g s\n", topic.c_str(),
                   std::chrono::duration<double>(timeout).count());
      return kNoAnswer;
    }
    for (const auto& l : lines) {
      if (count > 0 && printed >= count) break;
      std::printf("%s\n", l.c_str());
      ++printed;
    }
    std::fflush(stdout);
  }
  return kExitAccepted;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "teleopctl: commands, status and telemetry of a running teleopd over DDS, and a master "
      "station publishing poses to it.\n"
      "Exit codes: 0 accepted, 1 refused, 2 usage or DDS set-up, 3 no daemon answered."};
  app.require_subcommand(1);
  // `teleopctl status --once --timeout 1` as well as `teleopctl --timeout 1 status --once`.
  app.fallthrough();
  unsigned domain = 0;
  std::string dds_config = teleop::tools::default_dds_config();
  double timeout_s = 2.0;
  app.add_option("--domain", domain, "DDS domain id (teleopd's dds.domain)")
      ->check(CLI::Range(0U, 232U))
      ->capture_default_str();
  app.add_option("--dds-config", dds_config, "Cyclone DDS XML config (teleopd's dds.config_file)")
      ->capture_default_str();
  app.add_option("--timeout", timeout_s, "seconds to wait for the daemon's answer")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();

  Request request;
  bool once = false;
  std::string topic;
  int count = 0;
  auto* status = app.add_subcommand("status",
                                    "the daemon's state, faults, loop timing, master "
                                    "age and force, refreshed in place");
  status->add_flag("--once", once, "print one status line and exit");
  const std::pair<const char*, const char*> plain[] = {
      {"start", "start following (homing first where configured)"},
      {"hold", "stop following: the slave holds where it is"},
      {"enable", "the operator's enable: the mapping engages"},
      {"disable", "the mapping disengages: the slave holds"},
      {"clear", "clear a latched fault"},
      {"home", "move to the home pose, then hold"},
      {"reload", "re-read the config file's live-tunable keys"}};
  for (const auto& [name, help] : plain) {
    app.add_subcommand(name, help)->callback([&request, name = std::string(name)] {
      request.command = name;
    });
  }
  std::string clutch;
  app.add_subcommand("clutch", "press (on) or release (off) the clutch")
      ->callback([&] { request.command = clutch == "on" ? "clutch_on" : "clutch_off"; })
      ->add_option("state", clutch, "on | off")
      ->required()
      ->check(CLI::IsMember({"on", "off"}));
  std::string reduced;
  app.add_subcommand("reduced-speed",
                     "the reduced-speed mode: on caps every moving goal (any state); off lifts "
                     "the caps (only while the arm holds)")
      ->callback(
          [&] { request.command = reduced == "on" ? "reduced_speed_on" : "reduced_speed_off"; })
      ->add_option("state", reduced, "on | off")
      ->required()
      ->check(CLI::IsMember({"on", "off"}));
  auto* jog = app.add_subcommand(
      "jog", "from a hold: move one joint by a small step (controller.jog.max_step_rad at most)");
  jog->callback([&] { request.command = "jog"; });
  jog->add_option("joint", request.key, "the joint, 1 to 6")->required();
  jog->add_option("step", request.value, "the step [rad], e.g. 0.05 or -0.05")->required();
  std::string assignment;
  app.add_subcommand("set", "set a live-tunable key: set KEY=VALUE")
      ->callback([&] {
        const auto eq = assignment.find('=');
        if (eq == std::string::npos || eq == 0) {
          throw CLI::ValidationError("set", "expected KEY=VALUE, got '" + assignment + "'");
        }
        request = {"set", assignment.substr(0, eq), assignment.substr(eq + 1)};
      })
      ->add_option("assignment", assignment, "KEY=VALUE (VALUE in YAML syntax)")
      ->required();
  app.add_subcommand("get", "print a key's value in force")
      ->callback([&] { request.command = "get"; })
      ->add_option("key", request.key, "the config key")
      ->required();
  auto* echo_cmd = app.add_subcommand("echo", "print a topic's messages as JSON lines");
  echo_cmd->add_option("topic", topic, "e.g. rt/teleop/joint_states or /teleop/wrench")->required();
  echo_cmd->add_option("--count", count, "stop after this many messages (0: until Ctrl-C)");

  teleop::tools::MasterOptions master;
  std::string axis = "x";
  auto* master_cmd = app.add_subcommand(
      "master",
      "be the master station: publish poses on rt/teleop/master_pose (a sine along an axis, or "
      "a replay CSV) for a teleopd with master.source=dds; exits 3 if none reads them within "
      "--timeout");
  master_cmd->add_option("--axis", axis, "the sine's axis")
      ->check(CLI::IsMember({"x", "y", "z"}))
      ->capture_default_str();
  master_cmd->add_option("--amplitude", master.amplitude_m, "the sine's amplitude [m]")
      ->check(CLI::Range(0.0, 0.05))
      ->capture_default_str();
  master_cmd->add_option("--frequency", master.frequency_hz, "the sine's frequency [Hz]")
      ->check(CLI::Range(0.0, 5.0))
      ->capture_default_str();
  master_cmd->add_option("--rate", master.rate_hz, "poses a second [Hz]")
      ->check(CLI::Range(1.0, 2000.0))
      ->capture_default_str();
  master_cmd
      ->add_option("--duration", master.duration_s,
                   "seconds to publish (0: until Ctrl-C, or a replay's end)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  master_cmd
      ->add_option("--replay", master.replay,
                   "a CSV to replay at its times instead of the sine (master.replay's format: "
                   "time_s,x_m,y_m,z_m,qx,qy,qz,qw,clutch[,buttons])")
      ->check(CLI::ExistingFile);
  master_cmd->add_flag("--clutch", master.clutch,
                       "hold the clutch pressed (rt/teleop/master_buttons buttons[0]): the slave "
                       "holds");
  master_cmd->add_flag("--enable", master.enable,
                       "hold the enable pressed (rt/teleop/master_buttons buttons[1]): with "
                       "master.require_enable the slave follows only with it");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitAccepted : kExitUsage;
  }
  (void)std::signal(SIGINT, on_signal);
  (void)std::signal(SIGTERM, on_signal);
  const auto timeout = std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000.0));
  try {
    teleop::io::dds::Participant participant({domain, dds_config});
    if (status->parsed()) return teleop::tools::run_status(participant, once, timeout, g_stop);
    if (echo_cmd->parsed()) return echo(participant, topic, count, timeout);
    if (master_cmd->parsed()) {
      master.axis = axis[0];
      return teleop::tools::run_master(participant, master, timeout, g_stop);
    }
    return send(participant, request, timeout);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleopctl: %s\n", e.what());
    return kExitUsage;
  }
}
