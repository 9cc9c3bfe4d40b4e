#pragma once
// The requesting side of rt/teleop/command (teleopctl, tests): sends one command and waits, for
// a bounded time, for the rt/teleop/command_result that carries its id. Set-up-time code: it
// allocates and blocks; never on the loop thread.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <teleop/io/dds/participant.hpp>
#include <teleop/io/operator_command.hpp>

namespace teleop::io::dds {

class CommandClient {
 public:
  /// Throws std::runtime_error (DDS set-up).
  explicit CommandClient(Participant& participant);
  ~CommandClient();
  CommandClient(const CommandClient&) = delete;
  CommandClient& operator=(const CommandClient&) = delete;
  CommandClient(CommandClient&&) = delete;
  CommandClient& operator=(CommandClient&&) = delete;

  /// Sends command (its wire name, e.g. "start" or "set") with key and value and returns the
  /// reply with its id; std::nullopt when no server was found or none answered within timeout.
  /// The wire name is sent as given, so an unknown one reaches the server (which refuses it).
  [[nodiscard]] std::optional<CommandReply> request(const std::string& command,
                                                    const std::string& key,
                                                    const std::string& value,
                                                    std::chrono::milliseconds timeout);

 private:
  struct Entities;
  std::unique_ptr<Entities> entities_;
  std::uint64_t next_id_;
};

}  // namespace teleop::io::dds
