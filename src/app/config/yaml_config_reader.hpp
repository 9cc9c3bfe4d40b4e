#pragma once
// The reading side of ConfigVisitor: walks one YAML mapping, reads each key the visit function
// names (type, range, finiteness), records where it came from, and reports the first problem as
// a ConfigError located at FILE:LINE (or --set). finish() rejects the keys nobody asked for.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include <teleop/app/config/config_error.hpp>
#include <teleop/app/config/config_visitor.hpp>

#include "config_layers.hpp"

namespace teleop::app::detail {

struct ReadContext {
  std::string file;                      ///< the first config file, as named on the command line
  KeyFiles key_files;                    ///< the file each key came from (layered --config)
  std::set<std::string> override_keys;   ///< dotted keys written (or created) by --set
  std::string override_origin{"--set"};  ///< how errors name an override's place
  KeyOrigins* origins{nullptr};          ///< filled with every key's origin
};

class YamlConfigReader final : public ConfigVisitor {
 public:
  /// map must be a mapping or null; prefix is its dotted path ("" at the root); anchor_line is
  /// the line reported for keys missing from it.
  YamlConfigReader(const ReadContext& context, const YAML::Node& map, std::string prefix,
                   int anchor_line);

  /// Reads one mapping: first rejects the keys body does not name (so a misspelt key is
  /// reported before the defaults it leaves missing), then reads the keys body names.
  static void read_mapping(const ReadContext& context, const YAML::Node& map,
                           const std::string& prefix, int anchor_line,
                           const std::function<void(ConfigVisitor&)>& body);

  void number(std::string_view key, double& value, const Field& field) override;
  void integer(std::string_view key, std::int64_t& value, const Field& field) override;
  void unsigned_integer(std::string_view key, std::uint64_t& value, const Field& field) override;
  void boolean(std::string_view key, bool& value, const Field& field) override;
  void text(std::string_view key, std::string& value, const Field& field) override;
  void choice(std::string_view key, std::size_t& index, std::span<const char* const> names,
              const Field& field) override;
  void numbers(std::string_view key, std::span<double> values, const Field& field) override;
  void optional_numbers(std::string_view key, std::span<double> values, bool& present,
                        const Field& field) override;
  void number_list(std::string_view key, std::span<double> storage, std::size_t& count,
                   const Field& field) override;
  void integers(std::string_view key, std::span<std::int64_t> values, const Field& field) override;
  void section(std::string_view key, const std::function<void(ConfigVisitor&)>& body,
               const Field& field) override;

 private:
  /// The node of key (consumed), or an undefined node when absent (then required is checked).
  [[nodiscard]] YAML::Node take(std::string_view key, const Field& field, int* key_line = nullptr);
  /// Throws ConfigError for the first key of the mapping that is not in known.
  void reject_unknown(const std::vector<std::string>& known) const;
  [[nodiscard]] std::string full(std::string_view key) const;
  [[nodiscard]] int line_of(const YAML::Node& node) const;
  [[nodiscard]] std::string origin(const std::string& full_key, int line) const;
  /// The file that set full_key (its folder resolves the key's relative paths).
  [[nodiscard]] const std::string& file_of(const std::string& full_key) const;
  [[nodiscard]] bool from_override(const std::string& full_key) const;
  [[noreturn]] void fail(const std::string& full_key, const YAML::Node& node,
                         std::string_view reason) const;
  /// value, a path read for full_key, made absolute (see Field::path); "" is refused only for a
  /// required key.
  void resolve_path(const std::string& full_key, const YAML::Node& node, std::string& value,
                    const Field& field) const;
  [[nodiscard]] double read_number(const std::string& full_key, const YAML::Node& node,
                                   const Field& field) const;
  void read_numbers(std::string_view key, const YAML::Node& node, std::span<double> values,
                    const Field& field) const;
  [[nodiscard]] std::int64_t read_signed(const std::string& full_key, const YAML::Node& node,
                                         const Field& field) const;
  [[nodiscard]] std::uint64_t read_unsigned(const std::string& full_key, const YAML::Node& node,
                                            const Field& field) const;
  void check_range(const std::string& full_key, const YAML::Node& node, double value,
                   const Field& field) const;

  const ReadContext& context_;
  YAML::Node map_;
  std::string prefix_;
  int anchor_line_;
  int last_key_line_;  // line of the key take() found last (or the anchor when absent)
};

/// A node's value as it should appear after "got": the scalar, "null", or flow-style YAML,
/// shortened and made printable.
[[nodiscard]] std::string describe(const YAML::Node& node);

/// A config file larger than this is refused unread [bytes].
inline constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20;
/// The longest value an error message quotes after "got", and the longest key [characters].
inline constexpr std::size_t kMaxGotShown = 120;
/// The longest reason an error message gives [characters] (every fixed one is far shorter).
inline constexpr std::size_t kMaxReasonShown = 400;
/// The longest excerpt of the source line a syntax error quotes [characters].
inline constexpr std::size_t kMaxSourceExcerpt = 40;

/// text, at most max_chars long ("..." marks a cut), every byte outside printable ASCII shown as
/// \xNN: an error line never carries raw binary or a whole megabyte.
[[nodiscard]] std::string printable_excerpt(std::string_view text, std::size_t max_chars);

/// The config file's content. Throws ConfigError (key --config) when it cannot be read, is a
/// directory, a FIFO or a device, or is larger than kMaxConfigBytes.
[[nodiscard]] std::string read_config_text(const std::string& path);

/// The file's one YAML document. Throws ConfigError on a syntax error (quoting an excerpt of the
/// line) and on a second document (naming the lines of both).
[[nodiscard]] YAML::Node parse_config_document(const std::string& path, const std::string& text);

}  // namespace teleop::app::detail
