#pragma once
// Reads one of teleopd's topics and renders each message as one line of JSON, fields in the
// .msg's order (teleopctl echo, tests); and the daemon's diagnostics as key/value pairs
// (teleopctl status). Not for the loop: it allocates and blocks.

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <teleop/io/dds/participant.hpp>

namespace teleop::io::dds {

/// The topics teleopd uses, with the DDS type name of each ("rt/teleop/wrench" →
/// "geometry_msgs::msg::dds_::WrenchStamped_").
[[nodiscard]] std::vector<std::pair<std::string, std::string>> known_topics();

class TopicEcho {
 public:
  /// A reader of topic (a name from known_topics(), with or without the "rt/" prefix: ROS
  /// names work); throws std::invalid_argument for an unknown topic, std::runtime_error (DDS).
  TopicEcho(Participant& participant, const std::string& topic);
  ~TopicEcho();
  TopicEcho(const TopicEcho&) = delete;
  TopicEcho& operator=(const TopicEcho&) = delete;
  TopicEcho(TopicEcho&&) = delete;
  TopicEcho& operator=(TopicEcho&&) = delete;

  /// Waits up to timeout for messages and returns each as a line of JSON (empty: none came).
  [[nodiscard]] std::vector<std::string> take(std::chrono::milliseconds timeout);
  /// The DDS type name of the topic.
  [[nodiscard]] const std::string& type_name() const noexcept { return type_name_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string type_name_;
};

/// One rt/diagnostics status of teleopd: its level, message and key/value pairs.
struct DiagnosticsSnapshot {
  int level{0};                                             ///< 0 OK, 1 WARN, 2 ERROR
  std::string message;                                      ///< the state
  std::vector<std::pair<std::string, std::string>> values;  ///< key, value, in order
  /// The value of key ("" when absent).
  [[nodiscard]] std::string value(const std::string& key) const;
};

class DiagnosticsReader {
 public:
  explicit DiagnosticsReader(Participant& participant);  ///< throws std::runtime_error
  ~DiagnosticsReader();
  DiagnosticsReader(const DiagnosticsReader&) = delete;
  DiagnosticsReader& operator=(const DiagnosticsReader&) = delete;
  DiagnosticsReader(DiagnosticsReader&&) = delete;
  DiagnosticsReader& operator=(DiagnosticsReader&&) = delete;

  /// The newest teleopd status that arrives within timeout (std::nullopt: none did).
  [[nodiscard]] std::optional<DiagnosticsSnapshot> next(std::chrono::milliseconds timeout);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace teleop::io::dds
