#include "config_layers.hpp"

#include <teleop/app/config/config_error.hpp>

#include "yaml_config_reader.hpp"

namespace teleop::app::detail {

namespace {

constexpr const char* kReplaceTag = "!replace";

std::string joined(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::string key_text(const YAML::Node& key) {
  return key.IsScalar() ? key.Scalar() : describe(key);
}

int line_of(const YAML::Node& node) {
  return node.Mark().is_null() ? 1 : node.Mark().line + 1;
}

/// A key twice in one mapping of one file is a mistake (yaml-cpp keeps both), never a layer.
void check_no_duplicates(const YAML::Node& map, const std::string& prefix,
                         const std::string& file) {
  if (!map.IsMap()) return;
  std::map<std::string, int> seen;  // key → line
  for (const auto& entry : map) {
    const std::string key = key_text(entry.first);
    const auto [earlier, fresh] = seen.emplace(key, line_of(entry.first));
    if (!fresh) {
      throw ConfigError(file + ":" + std::to_string(line_of(entry.first)), joined(prefix, key),
                        "duplicate key; first at line " + std::to_string(earlier->second),
                        describe(entry.second));
    }
    check_no_duplicates(entry.second, joined(prefix, key), file);
  }
}

/// The entry of map whose key is key, as (key node, value node); undefined nodes when absent.
std::pair<YAML::Node, YAML::Node> find_entry(const YAML::Node& map, const std::string& key) {
  for (const auto& entry : map) {
    if (key_text(entry.first) == key) return {entry.first, entry.second};
  }
  return {YAML::Node(YAML::NodeType::Undefined), YAML::Node(YAML::NodeType::Undefined)};
}

/// key and everything under it now come from file (what an earlier layer set there is gone).
void record_whole(KeyFiles& files, const std::string& key, const std::string& file) {
  for (auto it = files.lower_bound(key); it != files.end() && it->first.starts_with(key);) {
    const char next = it->first.size() > key.size() ? it->first[key.size()] : '\0';
    it = next == '\0' || next == '.' || next == '[' ? files.erase(it) : std::next(it);
  }
  files[key] = file;
}

// force_insert keeps the given key and value nodes (and so their marks: each key keeps the line
// of the file it came from), where operator[] would make a new key node without one.
YAML::Node merged(const YAML::Node& base, const YAML::Node& layer, const std::string& prefix,
                  const std::string& file, KeyFiles& files) {
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& entry : base) {
    const std::string key = key_text(entry.first);
    const auto [layer_key, over] = find_entry(layer, key);
    const std::string k = joined(prefix, key);
    if (!over.IsDefined() || (over.IsNull() && entry.second.IsMap())) {
      out.force_insert(entry.first, entry.second);  // untouched, or an empty section
    } else if (over.IsMap() && entry.second.IsMap() && over.Tag() != kReplaceTag) {
      out.force_insert(entry.first, merged(entry.second, over, k, file, files));
    } else {
      out.force_insert(layer_key, over);
      record_whole(files, k, file);
    }
  }
  for (const auto& entry : layer) {
    const std::string key = key_text(entry.first);
    if (find_entry(base, key).second.IsDefined()) continue;
    out.force_insert(entry.first, entry.second);
    record_whole(files, joined(prefix, key), file);
  }
  return out;
}

}  // namespace

LayeredDocument read_layers(std::span<const std::string> paths) {
  LayeredDocument doc;
  doc.root = YAML::Node(YAML::NodeType::Map);
  for (const std::string& path : paths) {
    YAML::Node layer = parse_config_document(path, read_config_text(path));
    if (layer.IsNull()) layer = YAML::Node(YAML::NodeType::Map);
    if (!layer.IsMap()) {
      throw ConfigError(path + ":1", "(document)", "expected a mapping of sections",
                        describe(layer));
    }
    check_no_duplicates(layer, "", path);
    doc.root = merged(doc.root, layer, "", path, doc.key_files);
  }
  return doc;
}

const std::string& file_of(const KeyFiles& files, const std::string& key,
                           const std::string& fallback) {
  for (std::string k = key;;) {
    if (const auto it = files.find(k); it != files.end()) return it->second;
    const auto cut = k.find_last_of(".[");
    if (cut == std::string::npos) return fallback;
    k.resize(cut);
  }
}

}  // namespace teleop::app::detail
