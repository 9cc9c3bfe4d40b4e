#pragma once
// Several --config files as one document: each file is read and checked on its own (readable,
// one YAML mapping, no key twice), then laid over the ones before it, key by key. Mappings
// merge; any other value (a number, a string, a list) replaces the earlier one whole; a mapping
// tagged !replace replaces the earlier mapping whole; an empty section ("dds:") changes nothing.
// Every key remembers the file that set it, so errors and relative paths follow that file.

#include <map>
#include <span>
#include <string>

#include <yaml-cpp/yaml.h>

namespace teleop::app::detail {

/// Dotted key ("dds", "hardware.motors.ids") → the file whose value is in force. A key is
/// recorded where its value was set whole; its children are found through it.
using KeyFiles = std::map<std::string, std::string>;

struct LayeredDocument {
  YAML::Node root;     ///< the merged mapping (its nodes keep their own file's marks)
  KeyFiles key_files;  ///< which file set what
};

/// Reads paths in order, later keys winning. Throws ConfigError naming the file and line.
[[nodiscard]] LayeredDocument read_layers(std::span<const std::string> paths);

/// The file that set key (or a section above it), else fallback.
[[nodiscard]] const std::string& file_of(const KeyFiles& files, const std::string& key,
                                         const std::string& fallback);

}  // namespace teleop::app::detail
