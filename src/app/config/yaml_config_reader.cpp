#include "yaml_config_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

#include <teleop/app/config/text_format.hpp>
#include <teleop/model/regular_file.hpp>

namespace teleop::app::detail {

namespace {

// How far from 1 a squared norm may be and still be a unit vector: a normalised direction's
// rounding (a few ulps per component) is well inside it.
constexpr double kUnitTolerance = 16.0 * std::numeric_limits<double>::epsilon();

// Levenshtein distance, for the "did you mean" hint on an unknown key.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// A YAML integer scalar: an optional sign, then decimal digits, or 0x hex or 0o octal digits.
struct ParsedInteger {
  bool ok{false};        // the text is an integer (of any size)
  bool negative{false};  // it has a minus sign (and is not zero)
  bool overflow{false};  // its magnitude does not fit in 64 bits
  std::uint64_t magnitude{0};
};

ParsedInteger parse_integer(const std::string& text) {
  ParsedInteger p;
  std::string_view s(text);
  if (!s.empty() && (s.front() == '+' || s.front() == '-')) {
    p.negative = s.front() == '-';
    s.remove_prefix(1);
  }
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'o')) {
    base = s[1] == 'x' ? 16 : 8;
    s.remove_prefix(2);
  }
  if (s.empty() || s.front() == '+' || s.front() == '-') return p;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), p.magnitude, base);
  if (end != s.data() + s.size() || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    return p;
  }
  p.ok = true;
  p.overflow = ec == std::errc::result_out_of_range;
  p.negative = p.negative && (p.overflow || p.magnitude != 0);
  return p;
}

/// Line `line` (0-based) of content, without its indentation.
std::string_view source_line(std::string_view content, int line) {
  std::size_t begin = 0;
  for (int i = 0; i < line && begin != std::string_view::npos; ++i) {
    begin = content.find('\n', begin);
    if (begin != std::string_view::npos) ++begin;
  }
  if (begin == std::string_view::npos || begin > content.size()) return {};
  std::string_view text = content.substr(begin, content.find('\n', begin) - begin);
  const auto first = text.find_first_not_of(" \t");
  return first == std::string_view::npos ? std::string_view{} : text.substr(first);
}

/// The 1-based line of a document's start: the "---" that opens it (searched back from its
/// root's mark, no further than after_line), else the root's own line.
int document_line(const YAML::Node& doc, std::string_view text, int after_line) {
  std::vector<std::string_view> lines;
  for (std::size_t at = 0; at <= text.size();) {
    const auto next = text.find('\n', at);
    lines.push_back(text.substr(at, next == std::string_view::npos ? next : next - at));
    if (next == std::string_view::npos) break;
    at = next + 1;
  }
  const int mark = doc.Mark().is_null() ? static_cast<int>(lines.size()) : doc.Mark().line + 1;
  for (int line = std::min(mark, static_cast<int>(lines.size())); line > after_line; --line) {
    if (lines[static_cast<std::size_t>(line - 1)].substr(0, 3) == "---") return line;
  }
  return mark;
}

// yaml-cpp 0.7 (Debian 12's) loops for ever in LoadAll, allocating until the process is killed,
// on a document that opens with a token no node starts with (a ',' at the top: jbeder/yaml-cpp
// #1040, fixed upstream after 0.8.0): its parser reports a document each call without consuming a
// byte. This reads the documents' starts first; the mark of a start that did not move is
// returned (null when every document moved on).
class DocumentStarts final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    stalled_ = started_ && mark.pos == last_.pos;
    started_ = true;
    last_ = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  [[nodiscard]] bool stalled() const noexcept { return stalled_; }
  [[nodiscard]] const YAML::Mark& last() const noexcept { return last_; }

 private:
  bool started_{false};
  bool stalled_{false};
  YAML::Mark last_{YAML::Mark::null_mark()};
};

/// The mark where yaml-cpp's parser stops moving, or a null mark when it reads to the end.
YAML::Mark stalled_document(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  while (parser.HandleNextDocument(starts)) {
    if (starts.stalled()) return starts.last();
  }
  return YAML::Mark::null_mark();
}

}  // namespace

std::string printable_excerpt(std::string_view text, std::size_t max_chars) {
  std::string out;
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    std::string piece(1, ch);
    if (byte < 0x20 || byte >= 0x7f) {
      static constexpr char kHex[] = "0123456789abcdef";
      piece = {'\\', 'x', kHex[byte >> 4], kHex[byte & 0xf]};
    }
    if (out.size() + piece.size() > max_chars) {
      out.resize(std::min(out.size(), max_chars > 3 ? max_chars - 3 : 0));
      return out + "...";
    }
    out += piece;
  }
  return out;
}

std::string read_config_text(const std::string& path) {
  try {
    return model::read_regular_file(path, kMaxConfigBytes);
  } catch (const model::FileError& e) {
    throw ConfigError(path, "--config", e.what(), path);
  }
}

YAML::Node parse_config_document(const std::string& path, const std::string& text) {
  std::vector<YAML::Node> documents;
  const auto syntax_error = [&](const YAML::Mark& mark, const std::string& what) {
    const int line = mark.is_null() ? 0 : mark.line;
    const std::string_view shown = source_line(text, line);
    return ConfigError(
        path + ":" + std::to_string(line + 1), "(yaml)", "syntax error: " + what,
        shown.empty() ? std::string("\"\"") : printable_excerpt(shown, kMaxSourceExcerpt));
  };
  try {
    if (const YAML::Mark stall = stalled_document(text); !stall.is_null()) {
      throw syntax_error(stall,
                         "no YAML node starts at column " + std::to_string(stall.column + 1));
    }
    documents = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    throw syntax_error(e.mark, e.msg);
  }
  if (documents.size() > 1) {
    const int first = document_line(documents[0], text, 0);
    const int second = document_line(documents[1], text, first);
    throw ConfigError(path + ":" + std::to_string(second), "(document)",
                      "a second YAML document; the config is one document (the first starts at "
                      "line " +
                          std::to_string(first) + ")",
                      describe(documents[1]));
  }
  return documents.empty() ? YAML::Node() : documents[0];
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  if (node.IsNull()) return "null";
  std::string text;
  if (node.IsScalar()) {
    text = node.Scalar().empty() ? std::string("\"\"") : node.Scalar();
  } else {
    YAML::Node flow = YAML::Clone(node);  // a block collection keeps its style unless told
    flow.SetStyle(YAML::EmitterStyle::Flow);
    YAML::Emitter out;
    out << flow;
    text = out.c_str();
  }
  constexpr std::size_t kMaxShown = 80;
  return printable_excerpt(text, kMaxShown);
}

YamlConfigReader::YamlConfigReader(const ReadContext& context, const YAML::Node& map,
                                   std::string prefix, int anchor_line)
    : context_(context),
      map_(map),  // a YAML::Node is a handle: copying it shares the tree
      prefix_(std::move(prefix)),
      anchor_line_(anchor_line),
      last_key_line_(anchor_line) {}

std::string YamlConfigReader::full(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

int YamlConfigReader::line_of(const YAML::Node& node) const {
  if (!node.IsDefined()) return anchor_line_;
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? anchor_line_ : mark.line + 1;
}

bool YamlConfigReader::from_override(const std::string& full_key) const {
  // A key is --set's if it, or a section above it, was written or created by an override.
  for (std::string k = full_key;;) {
    if (context_.override_keys.count(k) != 0) return true;
    const auto cut = k.find_last_of(".[");
    if (cut == std::string::npos) return false;
    k.resize(cut);
  }
}

const std::string& YamlConfigReader::file_of(const std::string& full_key) const {
  return detail::file_of(context_.key_files, full_key, context_.file);
}

std::string YamlConfigReader::origin(const std::string& full_key, int line) const {
  if (from_override(full_key)) return context_.override_origin;
  return file_of(full_key) + ":" + std::to_string(std::max(line, 1));
}

void YamlConfigReader::fail(const std::string& full_key, const YAML::Node& node,
                            std::string_view reason) const {
  // An empty value's mark points past it; its key's line is the one to show.
  const int line = !node.IsDefined() || node.IsNull() ? last_key_line_ : line_of(node);
  throw ConfigError(origin(full_key, line), full_key, reason, describe(node));
}

YAML::Node YamlConfigReader::take(std::string_view key, const Field& field, int* key_line) {
  const std::string k = full(key);
  // Found by iterating, which never inserts and also gives the key's own line (a section's
  // missing keys are reported there).
  YAML::Node node(YAML::NodeType::Undefined);
  int line = anchor_line_;
  if (map_.IsMap()) {
    for (const auto& entry : map_) {
      if (entry.first.IsScalar() && entry.first.Scalar() == key) {
        node.reset(entry.second);
        line = line_of(entry.first);
        break;
      }
    }
  }
  if (key_line != nullptr) *key_line = line;
  last_key_line_ = line;
  if (!node.IsDefined()) {
    if (field.required) fail(k, node, "required key missing");
    context_.origins->set(k, origin(k, anchor_line_));
    return node;
  }
  context_.origins->set(k, origin(k, line));
  return node;
}

namespace {

// Collects the key names a visit function uses at one level, reading nothing.
class KeyCollector final : public ConfigVisitor {
 public:
  std::vector<std::string> keys;
  void number(std::string_view k, double&, const Field&) override { keys.emplace_back(k); }
  void integer(std::string_view k, std::int64_t&, const Field&) override { keys.emplace_back(k); }
  void unsigned_integer(std::string_view k, std::uint64_t&, const Field&) override {
    keys.emplace_back(k);
  }
  void boolean(std::string_view k, bool&, const Field&) override { keys.emplace_back(k); }
  void text(std::string_view k, std::string&, const Field&) override { keys.emplace_back(k); }
  void choice(std::string_view k, std::size_t&, std::span<const char* const>,
              const Field&) override {
    keys.emplace_back(k);
  }
  void numbers(std::string_view k, std::span<double>, const Field&) override {
    keys.emplace_back(k);
  }
  void optional_numbers(std::string_view k, std::span<double>, bool&, const Field&) override {
    keys.emplace_back(k);
  }
  void number_list(std::string_view k, std::span<double>, std::size_t&, const Field&) override {
    keys.emplace_back(k);
  }
  void integers(std::string_view k, std::span<std::int64_t>, const Field&) override {
    keys.emplace_back(k);
  }
  void section(std::string_view k, const std::function<void(ConfigVisitor&)>&,
               const Field&) override {
    keys.emplace_back(k);
  }
};

}  // namespace

void YamlConfigReader::read_mapping(const ReadContext& context, const YAML::Node& map,
                                    const std::string& prefix, int anchor_line,
                                    const std::function<void(ConfigVisitor&)>& body) {
  YamlConfigReader reader(context, map, prefix, anchor_line);
  KeyCollector collector;
  body(collector);
  reader.reject_unknown(collector.keys);
  body(reader);
}

void YamlConfigReader::reject_unknown(const std::vector<std::string>& known) const {
  if (!map_.IsMap()) return;
  std::vector<std::pair<std::string, int>> seen;  // key, line: the first of each wins nothing
  for (const auto& entry : map_) {
    const YAML::Node& key_node = entry.first;
    const std::string key = key_node.IsScalar() ? key_node.Scalar() : describe(key_node);
    const auto earlier =
        std::find_if(seen.begin(), seen.end(), [&](const auto& s) { return s.first == key; });
    if (earlier != seen.end()) {  // yaml-cpp keeps both; take() would silently use the first
      const std::string k = full(key);
      throw ConfigError(origin(k, line_of(key_node)), k,
                        "duplicate key; first at line " + std::to_string(earlier->second),
                        describe(entry.second));
    }
    seen.emplace_back(key, line_of(key_node));
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string reason = "unknown key";
    const auto nearest = std::min_element(known.begin(), known.end(),
                                          [&](const std::string& a, const std::string& b) {
                                            return edit_distance(key, a) < edit_distance(key, b);
                                          });
    // Close enough to be a typo: a third of the key's letters (at least one) differ.
    if (nearest != known.end() &&
        edit_distance(key, *nearest) <= std::max<std::size_t>(1, key.size() / 3)) {
      reason += "; did you mean " + *nearest + "?";
    }
    const std::string k = full(key);
    throw ConfigError(origin(k, line_of(key_node)), k, reason, describe(entry.second));
  }
}

void YamlConfigReader::check_range(const std::string& full_key, const YAML::Node& node,
                                   double value, const Field& field) const {
  if (field.min_exclusive ? !(value > field.min) : value < field.min) {
    fail(full_key, node,
         (field.min_exclusive ? "must be greater than " : "must be at least ") +
             shortest(field.min));
  }
  if (value > field.max) fail(full_key, node, "must be at most " + shortest(field.max));
  if (field.nonzero && value == 0.0) fail(full_key, node, "must not be zero");
}

double YamlConfigReader::read_number(const std::string& full_key, const YAML::Node& node,
                                     const Field& field) const {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
    fail(full_key, node, "expected a number");
  }
  if (!std::isfinite(value)) fail(full_key, node, "must be finite");
  check_range(full_key, node, value, field);
  return value;
}

// Integers are parsed and compared in their own 64-bit type: a value outside the field's
// bounds (which include the key's own type) is refused, never wrapped or rounded.
std::int64_t YamlConfigReader::read_signed(const std::string& full_key, const YAML::Node& node,
                                           const Field& field) const {
  const ParsedInteger p = node.IsScalar() ? parse_integer(node.Scalar()) : ParsedInteger{};
  if (!p.ok) fail(full_key, node, "expected an integer");
  const IntegerBounds<std::int64_t> b = signed_bounds(field);
  constexpr auto kMaxMagnitude =
      static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  if (p.negative && (p.overflow || p.magnitude > kMaxMagnitude + 1)) {
    fail(full_key, node, "must be at least " + std::to_string(b.min));
  }
  if (!p.negative && (p.overflow || p.magnitude > kMaxMagnitude)) {
    fail(full_key, node, "must be at most " + std::to_string(b.max));
  }
  // -(m − 1) − 1 reaches INT64_MIN without overflowing.
  const std::int64_t value = p.negative ? -static_cast<std::int64_t>(p.magnitude - 1) - 1
                                        : static_cast<std::int64_t>(p.magnitude);
  if (value < b.min) fail(full_key, node, "must be at least " + std::to_string(b.min));
  if (value > b.max) fail(full_key, node, "must be at most " + std::to_string(b.max));
  if (field.nonzero && value == 0) fail(full_key, node, "must not be zero");
  return value;
}

std::uint64_t YamlConfigReader::read_unsigned(const std::string& full_key, const YAML::Node& node,
                                              const Field& field) const {
  const ParsedInteger p = node.IsScalar() ? parse_integer(node.Scalar()) : ParsedInteger{};
  if (!p.ok) fail(full_key, node, "expected an integer");
  const IntegerBounds<std::uint64_t> b = unsigned_bounds(field);
  if (p.negative || p.magnitude < b.min) {
    fail(full_key, node, "must be at least " + std::to_string(b.min));
  }
  if (p.overflow || p.magnitude > b.max) {
    fail(full_key, node, "must be at most " + std::to_string(b.max));
  }
  if (field.nonzero && p.magnitude == 0) fail(full_key, node, "must not be zero");
  return p.magnitude;
}

void YamlConfigReader::number(std::string_view key, double& value, const Field& field) {
  const YAML::Node node = take(key, field);
  if (node.IsDefined()) value = read_number(full(key), node, field);
}

void YamlConfigReader::integer(std::string_view key, std::int64_t& value, const Field& field) {
  const YAML::Node node = take(key, field);
  if (node.IsDefined()) value = read_signed(full(key), node, field);
}

void YamlConfigReader::unsigned_integer(std::string_view key, std::uint64_t& value,
                                        const Field& field) {
  const YAML::Node node = take(key, field);
  if (node.IsDefined()) value = read_unsigned(full(key), node, field);
}

void YamlConfigReader::boolean(std::string_view key, bool& value, const Field& field) {
  const YAML::Node node = take(key, field);
  if (!node.IsDefined()) return;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    fail(full(key), node, "expected true or false");
  }
}

void YamlConfigReader::text(std::string_view key, std::string& value, const Field& field) {
  const YAML::Node node = take(key, field);
  if (!node.IsDefined()) return;
  if (!node.IsScalar()) fail(full(key), node, "expected a string");
  value = node.Scalar();
  if (field.path) resolve_path(full(key), node, value, field);
}

void YamlConfigReader::resolve_path(const std::string& full_key, const YAML::Node& node,
                                    std::string& value, const Field& field) const {
  if (value.empty()) {
    if (field.required) fail(full_key, node, "must not be empty");
    return;  // "" is the key's documented "none" (or its default)
  }
  // A path in a file is relative to that file's folder, one from --set to the working
  // directory; either way it is made absolute here, so it means one file wherever it is used.
  namespace fs = std::filesystem;
  const fs::path p(value);
  if (p.is_relative()) {
    const fs::path base = from_override(full_key)
                              ? fs::current_path()
                              : fs::absolute(fs::path(file_of(full_key))).parent_path();
    value = (base / p).lexically_normal().string();
  }
}

void YamlConfigReader::choice(std::string_view key, std::size_t& index,
                              std::span<const char* const> names, const Field& field) {
  const YAML::Node node = take(key, field);
  if (!node.IsDefined()) return;
  if (node.IsScalar()) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (node.Scalar() == names[i]) {
        index = i;
        return;
      }
    }
  }
  std::string reason = "must be one of ";
  for (std::size_t i = 0; i < names.size(); ++i) reason += (i ? ", " : "") + std::string(names[i]);
  fail(full(key), node, reason);
}

void YamlConfigReader::numbers(std::string_view key, std::span<double> values, const Field& field) {
  const YAML::Node node = take(key, field);
  if (node.IsDefined()) read_numbers(key, node, values, field);
}

void YamlConfigReader::optional_numbers(std::string_view key, std::span<double> values,
                                        bool& present, const Field& field) {
  const YAML::Node node = take(key, field);
  present = node.IsDefined();
  if (present) read_numbers(key, node, values, field);
}

void YamlConfigReader::read_numbers(std::string_view key, const YAML::Node& node,
                                    std::span<double> values, const Field& field) const {
  const std::string k = full(key);
  if (!node.IsSequence() || node.size() != values.size()) {
    fail(k, node, "expected a list of " + std::to_string(values.size()) + " numbers");
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = read_number(k + "[" + std::to_string(i) + "]", node[i], field);
  }
  if (field.normalise) {
    // Scaled by the largest component first: squaring 1e155 would overflow (and 1e-170
    // underflow) to a zero norm; any non-zero direction normalises exactly.
    double scale = 0.0;
    for (const double x : values) scale = std::max(scale, std::abs(x));
    if (!(scale > 0.0)) fail(k, node, "must not be the zero vector");
    // A unit vector to rounding is kept as written: normalising one again can move its last bit,
    // so a printed config would not read back as itself (the config fuzzer's round trip).
    double unit2 = 0.0;
    for (const double x : values) unit2 += x * x;
    if (std::abs(unit2 - 1.0) <= kUnitTolerance) return;
    double norm2 = 0.0;
    for (const double x : values) norm2 += (x / scale) * (x / scale);
    const double norm = std::sqrt(norm2);
    for (double& x : values) x = (x / scale) / norm;
  }
}

void YamlConfigReader::number_list(std::string_view key, std::span<double> storage,
                                   std::size_t& count, const Field& field) {
  const YAML::Node node = take(key, field);
  if (!node.IsDefined()) return;
  if (!node.IsSequence() || node.size() == 0 || node.size() > storage.size()) {
    fail(full(key), node, "expected a list of 1 to " + std::to_string(storage.size()) + " numbers");
  }
  count = node.size();
  read_numbers(key, node, storage.first(count), field);
}

void YamlConfigReader::integers(std::string_view key, std::span<std::int64_t> values,
                                const Field& field) {
  const YAML::Node node = take(key, field);
  if (!node.IsDefined()) return;
  const std::string k = full(key);
  if (!node.IsSequence() || node.size() != values.size()) {
    fail(k, node, "expected a list of " + std::to_string(values.size()) + " integers");
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = read_signed(k + "[" + std::to_string(i) + "]", node[i], field);
  }
}

void YamlConfigReader::section(std::string_view key,
                               const std::function<void(ConfigVisitor&)>& body,
                               const Field& field) {
  int key_line = anchor_line_;
  const YAML::Node node = take(key, field, &key_line);
  if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
    fail(full(key), node, "expected a mapping");
  }
  read_mapping(context_, node.IsDefined() ? node : YAML::Node(), full(key), key_line, body);
}

}  // namespace teleop::app::detail
