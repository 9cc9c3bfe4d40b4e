#pragma once
// A start-up configuration error. what() is the one line the daemon prints before exiting 2:
//   FILE:LINE: KEY: reason (got VALUE)      a key of the config file
//   --set: KEY: reason (got VALUE)          a --set override
//   --summary-json: reason (got VALUE)      a command-line option that is its own key (KEY empty)
// The line is left out when there is none (a file that cannot be read).

#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

namespace teleop::app {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& origin, std::string_view key, std::string_view reason,
              std::string_view got);
  [[nodiscard]] const std::string& key() const noexcept { return key_; }

 private:
  std::string key_;
};

/// Where each resolved key came from ("config/sim.yaml:12" or "--set"), so that checks made after
/// loading (the URDF, the hardware, the real-time request) report in the same one-line form.
class KeyOrigins {
 public:
  void set(const std::string& key, const std::string& origin) { origins_[key] = origin; }
  /// The origin of key, or of its closest recorded parent, or the config file itself.
  [[nodiscard]] std::string of(const std::string& key) const;
  /// A ConfigError located at key.
  [[nodiscard]] ConfigError error(const std::string& key, std::string_view reason,
                                  std::string_view got) const {
    return {of(key), key, reason, got};
  }
  void set_file(const std::string& file) { file_ = file; }
  [[nodiscard]] const std::string& file() const noexcept { return file_; }

 private:
  std::map<std::string, std::string> origins_;
  std::string file_;
};

}  // namespace teleop::app
