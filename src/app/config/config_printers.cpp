// The two writing sides of ConfigVisitor: the resolved config as YAML (--check-config) and the
// configuration reference as a Markdown table (docs/configuration.md).

#include <sstream>

#include <teleop/app/config/config.hpp>

#include <teleop/app/config/text_format.hpp>

namespace teleop::app {

namespace {

std::string join_numbers(std::span<const double> values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
    s += (i ? ", " : "") + detail::shortest(values[i]);
  return s + "]";
}

std::string join_integers(std::span<const std::int64_t> values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + std::to_string(values[i]);
  return s + "]";
}

// A visitor that turns each value into its YAML text, the same for every writer of values.
class ValueWriter : public ConfigVisitor {
 public:
  void number(std::string_view key, double& value, const Field& f) override {
    write(key, detail::shortest(value), f);
  }
  void integer(std::string_view key, std::int64_t& value, const Field& f) override {
    write(key, std::to_string(value), f);
  }
  void unsigned_integer(std::string_view key, std::uint64_t& value, const Field& f) override {
    write(key, std::to_string(value), f);
  }
  void boolean(std::string_view key, bool& value, const Field& f) override {
    write(key, value ? "true" : "false", f);
  }
  void text(std::string_view key, std::string& value, const Field& f) override {
    write(key, detail::quoted(value), f);
  }
  void choice(std::string_view key, std::size_t& index, std::span<const char* const> names,
              const Field& f) override {
    write(key, names[index], f);
  }
  void numbers(std::string_view key, std::span<double> values, const Field& f) override {
    write(key, join_numbers(values), f);
  }
  void optional_numbers(std::string_view key, std::span<double> values, bool& present,
                        const Field& f) override {
    if (present) {
      write(key, join_numbers(values), f);
    } else {
      write_absent(key, f);
    }
  }
  void number_list(std::string_view key, std::span<double> storage, std::size_t& count,
                   const Field& f) override {
    write(key, join_numbers(storage.first(count)), f);
  }
  void integers(std::string_view key, std::span<std::int64_t> values, const Field& f) override {
    write(key, join_integers(values), f);
  }

 protected:
  virtual void write(std::string_view key, const std::string& value, const Field& f) = 0;
  virtual void write_absent(std::string_view key, const Field& f) = 0;
};

class YamlPrinter final : public ValueWriter {
 public:
  YamlPrinter(std::string& out, std::string indent) : out_(out), indent_(std::move(indent)) {}

  void section(std::string_view key, const std::function<void(ConfigVisitor&)>& body,
               const Field&) override {
    out_ += indent_ + std::string(key) + ":\n";
    YamlPrinter child(out_, indent_ + "  ");
    body(child);
  }

 private:
  void write(std::string_view key, const std::string& value, const Field& f) override {
    out_ += indent_ + std::string(key) + ": " + value;
    if (*f.unit != '\0') out_ += std::string("  # ") + f.unit;
    out_ += '\n';
  }
  void write_absent(std::string_view key, const Field& f) override {
    // A comment: the printed config reads back with the key still absent.
    out_ += indent_ + "# " + std::string(key) + ": not set, " + f.absent + "\n";
  }

  std::string& out_;
  std::string indent_;
};

// Every key's dotted name and value, for get, set and reload.
class EntryCollector final : public ValueWriter {
 public:
  EntryCollector(std::vector<ConfigEntry>& out, std::string prefix)
      : out_(out), prefix_(std::move(prefix)) {}

  void section(std::string_view key, const std::function<void(ConfigVisitor&)>& body,
               const Field&) override {
    EntryCollector child(out_, prefix_ + std::string(key) + ".");
    body(child);
  }

 private:
  void write(std::string_view key, const std::string& value, const Field& f) override {
    out_.push_back({prefix_ + std::string(key), value, f.live});
  }
  void write_absent(std::string_view key, const Field& f) override {
    out_.push_back(
        {prefix_ + std::string(key), std::string("(not set: ") + f.absent + ")", f.live});
  }

  std::vector<ConfigEntry>& out_;
  std::string prefix_;
};

// An integer key's range is always shown whole, the type's own limits included.
template <class T>
std::string integer_range_text(const IntegerBounds<T>& b) {
  return std::to_string(b.min) + " … " + std::to_string(b.max);
}

std::string range_text(const Field& f) {
  const auto num = [](double x) { return detail::shortest(x); };
  const bool has_min = f.min > -kUnbounded;
  const bool has_max = f.max < kUnbounded;
  std::string s;
  if (has_min && has_max && !f.min_exclusive) {
    s = num(f.min) + " … " + num(f.max);
  } else if (has_min && has_max) {
    s = "> " + num(f.min) + ", ≤ " + num(f.max);
  } else if (has_min) {
    s = (f.min_exclusive ? "> " : "≥ ") + num(f.min);
  } else if (has_max) {
    s = "≤ " + num(f.max);
  }
  if (f.nonzero) s += s.empty() ? "≠ 0" : ", ≠ 0";
  return s;
}

class MarkdownReference final : public ConfigVisitor {
 public:
  MarkdownReference(std::string& out, std::string prefix) : out_(out), prefix_(std::move(prefix)) {}

  void number(std::string_view key, double& value, const Field& f) override {
    row(key, typed("number", range_text(f)), detail::shortest(value), f);
  }
  void integer(std::string_view key, std::int64_t& value, const Field& f) override {
    row(key, typed("integer", integer_range_text(signed_bounds(f))), std::to_string(value), f);
  }
  void unsigned_integer(std::string_view key, std::uint64_t& value, const Field& f) override {
    row(key, typed("integer", integer_range_text(unsigned_bounds(f))), std::to_string(value), f);
  }
  void boolean(std::string_view key, bool& value, const Field& f) override {
    row(key, "bool", value ? "true" : "false", f);
  }
  void text(std::string_view key, std::string& value, const Field& f) override {
    row(key, f.path ? "path" : "string", value.empty() ? "\"\"" : value, f);
  }
  void choice(std::string_view key, std::size_t& index, std::span<const char* const> names,
              const Field& f) override {
    std::string t;
    for (std::size_t i = 0; i < names.size(); ++i) t += (i ? " \\| " : "") + std::string(names[i]);
    row(key, t, names[index], f);
  }
  void numbers(std::string_view key, std::span<double> values, const Field& f) override {
    std::string t = std::to_string(values.size()) + " numbers";
    const std::string r = range_text(f);
    if (!r.empty()) t += ", each " + r;
    if (f.normalise) t += " (unit vector)";
    row(key, t, join_numbers(values), f);
  }
  void optional_numbers(std::string_view key, std::span<double> values, bool& present,
                        const Field& f) override {
    const std::string t = std::to_string(values.size()) + " numbers, optional";
    if (present) {
      row(key, t, join_numbers(values), f);
    } else {
      cells(key, t, std::string("absent: ") + f.absent, f);
    }
  }
  void number_list(std::string_view key, std::span<double> storage, std::size_t& count,
                   const Field& f) override {
    std::string t = "1 … " + std::to_string(storage.size()) + " numbers";
    const std::string r = range_text(f);
    if (!r.empty()) t += ", each " + r;
    row(key, t, join_numbers(storage.first(count)), f);
  }
  void integers(std::string_view key, std::span<std::int64_t> values, const Field& f) override {
    row(key,
        std::to_string(values.size()) + " integers, each " + integer_range_text(signed_bounds(f)),
        join_integers(values), f);
  }
  void section(std::string_view key, const std::function<void(ConfigVisitor&)>& body,
               const Field&) override {
    MarkdownReference child(out_, prefix_ + std::string(key) + ".");
    body(child);
  }

 private:
  static std::string typed(const char* type, const std::string& range) {
    return range.empty() ? std::string(type) : std::string(type) + ", " + range;
  }
  void row(std::string_view key, const std::string& type, const std::string& def, const Field& f) {
    cells(key, type, f.required ? std::string("required") : "`" + def + "`", f);
  }
  void cells(std::string_view key, const std::string& type, const std::string& default_cell,
             const Field& f) {
    out_ += "| `" + prefix_ + std::string(key) + "` | " + type + " | " + default_cell + " | " +
            f.unit + " | " + f.doc + (f.live ? " **(live)**" : "") + " |\n";
  }

  std::string& out_;
  std::string prefix_;
};

}  // namespace

std::string to_yaml(const Config& config) {
  Config copy = config;  // the visitor interface is read-write; printing changes nothing
  std::string out;
  YamlPrinter printer(out, "");
  visit_config(printer, copy);
  return out;
}

std::vector<ConfigEntry> config_entries(const Config& config) {
  Config copy = config;
  std::vector<ConfigEntry> entries;
  EntryCollector collector(entries, "");
  visit_config(collector, copy);
  return entries;
}

std::string config_reference_markdown() {
  Config defaults;
  std::string out =
      "| key | type | default | unit | meaning |\n"
      "|---|---|---|---|---|\n";
  MarkdownReference reference(out, "");
  visit_config(reference, defaults);
  return out;
}

}  // namespace teleop::app
