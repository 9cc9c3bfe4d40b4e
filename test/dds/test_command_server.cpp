// CommandServer and CommandClient in one process, and teleopctl as a process, against a test
// handler: every command reaches the handler with its kind, key and value; refusals come back
// refused; an unknown name is refused by the server and counted; no server means a timeout.

#include <mutex>
#include <vector>

#include <gtest/gtest.h>

#include <teleop/io/dds/client/command_client.hpp>
#include <teleop/io/dds/command_server.hpp>

#include "../e2e/run_teleopd.hpp"
#include "dds_peer.hpp"

namespace teleop::test {
namespace {

using namespace std::chrono_literals;

// Accepts everything but "set" of a key named "locked", and echoes the request.
class TestHandler final : public io::CommandHandler {
 public:
  io::CommandReply handle(const io::OperatorCommand& c) noexcept override {
    const std::lock_guard lock(mutex_);
    seen_.push_back(c);
    io::CommandReply r;
    r.id = 0;  // the server puts the request's id in the reply whatever the handler says
    r.accepted = !(c.kind == io::CommandKind::kSet && c.key == "locked");
    r.message = std::string(r.accepted ? "did " : "refused ") + io::to_string(c.kind);
    r.value = c.kind == io::CommandKind::kGet ? "42" : c.value;
    return r;
  }
  std::vector<io::OperatorCommand> seen() {
    const std::lock_guard lock(mutex_);
    return seen_;
  }

 private:
  std::mutex mutex_;
  std::vector<io::OperatorCommand> seen_;
};

class CommandTest : public ::testing::Test {
 protected:
  TestHandler handler;
  io::dds::Participant participant{test_options()};
  io::dds::CommandServer server{participant, handler};

  e2e::RunResult teleopctl(std::vector<std::string> args, double timeout_s = 2.0) {
    e2e::Process p(teleopctl_args(args, timeout_s), {}, teleopctl_path());
    return p.wait(30.0);
  }
};

TEST_F(CommandTest, ClientGetsTheHandlersReplyWithItsOwnId) {
  io::dds::Participant client_participant(test_options());
  io::dds::CommandClient client(client_participant);
  const auto reply = client.request("set", "impedance.stiffness", "[1,2,3,4,5,6]", 5s);
  ASSERT_TRUE(reply.has_value());
  EXPECT_TRUE(reply->accepted);
  EXPECT_NE(reply->id, 0U);
  EXPECT_EQ(reply->message, "did set");
  EXPECT_EQ(reply->value, "[1,2,3,4,5,6]");
  const auto seen = handler.seen();
  ASSERT_EQ(seen.size(), 1U);
  EXPECT_EQ(seen[0].id, reply->id);
  EXPECT_EQ(seen[0].key, "impedance.stiffness");
}

TEST_F(CommandTest, AnUnknownCommandIsRefusedByTheServerAndCounted) {
  io::dds::Participant client_participant(test_options());
  io::dds::CommandClient client(client_participant);
  const auto reply = client.request("self_destruct", "", "", 5s);
  ASSERT_TRUE(reply.has_value());
  EXPECT_FALSE(reply->accepted);
  EXPECT_NE(reply->message.find("unknown command 'self_destruct'"), std::string::npos);
  EXPECT_EQ(server.unknown(), 1U);
  EXPECT_TRUE(handler.seen().empty());  // the handler never saw it
}

TEST_F(CommandTest, TeleopctlSendsEveryCommandAndExitsZeroWhenAccepted) {
  const std::vector<std::pair<std::vector<std::string>, io::CommandKind>> cases{
      {{"start"}, io::CommandKind::kStart},
      {{"hold"}, io::CommandKind::kHold},
      {{"enable"}, io::CommandKind::kEnable},
      {{"disable"}, io::CommandKind::kDisable},
      {{"clutch", "on"}, io::CommandKind::kClutchOn},
      {{"clutch", "off"}, io::CommandKind::kClutchOff},
      {{"clear"}, io::CommandKind::kClearFault},
      {{"home"}, io::CommandKind::kHome},
      {{"reload"}, io::CommandKind::kReload},
      {{"get", "mapping.scale_position"}, io::CommandKind::kGet},
      {{"set", "mapping.scale_position=0.5"}, io::CommandKind::kSet},
  };
  for (const auto& [args, kind] : cases) {
    const e2e::RunResult r = teleopctl(args);
    EXPECT_EQ(r.exit_code, 0) << args[0] << ": " << r.out << r.err;
    EXPECT_NE(r.out.find(std::string("accepted: did ") + io::to_string(kind)), std::string::npos)
        << r.out;
  }
  const auto seen = handler.seen();
  ASSERT_EQ(seen.size(), cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) EXPECT_EQ(seen[i].kind, cases[i].second);
  EXPECT_EQ(seen[9].key, "mapping.scale_position");
  EXPECT_EQ(seen[10].key, "mapping.scale_position");
  EXPECT_EQ(seen[10].value, "0.5");
}

TEST_F(CommandTest, TeleopctlPrintsTheValueOfGet) {
  const e2e::RunResult r = teleopctl({"get", "impedance.stiffness"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("value: 42"), std::string::npos) << r.out;
}

TEST_F(CommandTest, TeleopctlExitsOneWhenRefused) {
  const e2e::RunResult r = teleopctl({"set", "locked=1"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("refused: refused set"), std::string::npos) << r.out;
}

TEST_F(CommandTest, TeleopctlRefusesBadArgumentsWithoutSending) {
  EXPECT_EQ(teleopctl({"set", "no_equals_sign"}).exit_code, 2);
  EXPECT_EQ(teleopctl({"clutch", "sideways"}).exit_code, 2);
  EXPECT_EQ(teleopctl({"fly"}).exit_code, 2);
  EXPECT_TRUE(handler.seen().empty());
}

TEST(TeleopctlWithoutDaemon, TimesOutWithExitThreeForACommandAndForStatus) {
  // A domain nobody serves: this process's own plus 1 (a server of this test runs on its own).
  const std::string domain = std::to_string(test_domain() + 1);
  const std::string ctl = std::string(TELEOP_BINARY_DIR) + "/teleopctl";
  for (const std::vector<std::string>& cmd :
       {std::vector<std::string>{"start"}, std::vector<std::string>{"status", "--once"},
        std::vector<std::string>{"echo", "rt/teleop/joint_states", "--count", "1"}}) {
    std::vector<std::string> args{"--domain",        domain,      "--dds-config",
                                  loopback_config(), "--timeout", "0.3"};
    args.insert(args.end(), cmd.begin(), cmd.end());
    e2e::Process p(args, {}, ctl);
    const e2e::RunResult r = p.wait(30.0);
    EXPECT_EQ(r.exit_code, 3) << cmd[0] << ": " << r.out << r.err;
    EXPECT_NE(r.err.find("within 0.3 s"), std::string::npos) << r.err;
  }
}

TEST(TeleopctlConfig, AMissingDdsConfigIsAnErrorNotCyclonesDefault) {
  e2e::Process p({"--dds-config", "/nonexistent/cyclone.xml", "--timeout", "0.3", "start"}, {},
                 std::string(TELEOP_BINARY_DIR) + "/teleopctl");
  const e2e::RunResult r = p.wait(30.0);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/cyclone.xml"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace teleop::test
