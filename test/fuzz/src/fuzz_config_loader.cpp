// Fuzzes the config loader as teleopd's command line drives it: --config files laid one over
// the other (config_layers) and --set overrides, read by the YAML reader into the typed Config.
// The input is split at NUL bytes: the first part is the first file, a part starting with \x01
// another layered file, any other part one --set KEY=VALUE. Every failure must be a ConfigError
// with one line that names its place (a file and line, --set or --config); anything else that
// escapes (a YAML::Exception, a std::out_of_range) is a crash. What loads must print (to_yaml,
// as --check-config) to a file that loads to the same config, and re-reading it with no
// override (a live reload's path) must change nothing.

#include <array>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>
#include <vector>

// The header moves with src/app's split into folders; either place is the same header.
#if __has_include(<teleop/app/config/config.hpp>)
#include <teleop/app/config/config.hpp>
#else
#include <teleop/app/config.hpp>
#endif

#include "fuzz_support.hpp"

namespace app = teleop::app;

namespace {

constexpr char kLayerMark = '\x01';
constexpr std::size_t kMaxLayers = 3;

std::string work_dir() {  // one per process, removed at exit
  static const std::string dir = [] {
    std::string pattern = "/tmp/teleop-fuzz-config-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) std::abort();
    return pattern;
  }();
  return dir;
}

std::string write_file(const std::string& name, std::string_view text) {
  const std::string path = work_dir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  FUZZ_CHECK(!out.fail());
  return path;
}

bool starts_with(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

// The error's one line starts with its place: FILE:LINE, --set or --config.
void check_error(const app::ConfigError& e, const std::vector<std::string>& paths) {
  const std::string_view what = e.what();
  FUZZ_CHECK(!what.empty() && what.find('\n') == std::string_view::npos);
  bool placed = starts_with(what, "--set") || starts_with(what, "--config");
  for (const std::string& p : paths) placed = placed || starts_with(what, p + ":");
  if (!placed) std::fprintf(stderr, "unplaced error: %s\n", e.what());
  FUZZ_CHECK(placed);
}

void check_loaded(const app::Config& config) {
  const std::string printed = app::to_yaml(config);
  const std::string path = write_file("printed.yaml", printed);
  std::string again;
  try {
    again = app::to_yaml(app::load_config(path).config);
  } catch (const app::ConfigError& e) {
    std::fprintf(stderr, "the printed config does not load: %s\n%s\n", e.what(), printed.c_str());
    std::abort();
  }
  if (again != printed)
    std::fprintf(stderr, "printed:\n%s\nreloaded:\n%s\n", printed.c_str(), again.c_str());
  FUZZ_CHECK(again == printed);
  FUZZ_CHECK(app::to_yaml(app::with_overrides(config, {}, "reload")) == printed);
}

void seeds(const teleop::fuzz::SeedSink& sink) {
  const auto shipped = [](const char* name) {
    std::ifstream in(std::string(TELEOP_SOURCE_DIR) + "/config/" + name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const auto emit = [&sink](std::string_view name, const std::string& text) {
    sink(name, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  };
  // The shipped files as they are (the run also reads config/ itself), then with overrides
  // as the docs use them, and the bench config with rig-sim's calibration laid over it.
  const std::string sim = shipped("sim.yaml");
  std::string with_sets = sim;
  for (const char* set :
       {"impedance.enabled=true", "impedance.stiffness=[500, 500, 500, 5, 5, 5]",
        "mapping.scale_position=0.5", "controller.home_q_rad.2=-0.3", "loop.rate_hz=500",
        "log.file=run.csv", "reference.waveform=circle", "hardware.motors.driver=sim"}) {
    with_sets.append(1, '\0').append(set);
  }
  emit("sim_with_sets", with_sets);
  emit("bench_with_calibration",
       shipped("bench.yaml") + '\0' + kLayerMark + shipped("rig-sim-calibration.yaml"));
  std::string bad_sets = sim;
  for (const char* set : {"impedance.stiffness=[1, 2", "robot..urdf=x", "=3", "loop.rate_hz.0=1",
                          "controller.home_q_rad.9=0", "loop.rate_hz=1e999"}) {
    bad_sets.append(1, '\0').append(set);
  }
  emit("sim_bad_set", bad_sets);
  emit("replace_tag", sim + '\0' + kLayerMark + "reference: !replace\n  waveform: step\n");
  emit("two_documents", "loop:\n  rate_hz: 1000\n---\nloop:\n  rate_hz: 2000\n");
  emit("duplicate_key", "loop:\n  rate_hz: 1000\n  rate_hz: 500\n");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  teleop::fuzz::write_seeds_if_asked(seeds);
  // Made before the handler is registered, so it is destroyed after the handler has run.
  (void)work_dir();
  std::atexit([] { (void)std::system(("rm -rf " + work_dir()).c_str()); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> paths;
  std::vector<std::string> overrides;
  std::size_t start = 0;
  for (std::size_t part = 0; start <= in.size(); ++part) {
    const std::size_t end = std::min(in.find('\0', start), in.size());
    const std::string_view text = in.substr(start, end - start);
    start = end + 1;
    if (part == 0 || (!text.empty() && text[0] == kLayerMark && paths.size() < kMaxLayers)) {
      paths.push_back(write_file("layer" + std::to_string(paths.size()) + ".yaml",
                                 part == 0 ? text : text.substr(1)));
    } else {
      overrides.emplace_back(text);
    }
  }
  app::LoadedConfig loaded;
  try {
    loaded = app::load_config(paths, overrides);
  } catch (const app::ConfigError& e) {
    check_error(e, paths);
    return 0;
  }
  check_loaded(loaded.config);
  return 0;
}
