#pragma once
// What every fuzz target shares: an invariant check that stops the run with the failed condition
// (libFuzzer then saves the input as a crash artifact), and the seed corpus writer: a target run
// with TELEOP_FUZZ_WRITE_SEEDS=DIR writes its seeds, built with the project's own encoders, into
// DIR and exits (test/fuzz/<target>/ holds them; docs/fuzzing.md says how they are renewed).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

// A macro, not a function: the message names the target's own file and line.
#define FUZZ_CHECK(condition)                                                                \
  do {                                                                                       \
    if (!(condition)) {                                                                      \
      std::fprintf(stderr, "%s:%d: invariant broken: %s\n", __FILE__, __LINE__, #condition); \
      std::abort();                                                                          \
    }                                                                                        \
  } while (false)

// A target's LLVMFuzzerInitialize when it needs nothing but its seeds written on request.
#define TELEOP_FUZZ_SEEDS(make)                        \
  extern "C" int LLVMFuzzerInitialize(int*, char***) { \
    teleop::fuzz::write_seeds_if_asked(make);          \
    return 0;                                          \
  }

namespace teleop::fuzz {

using Bytes = std::vector<std::uint8_t>;
/// Writes one seed file.
using SeedSink = std::function<void(std::string_view name, std::span<const std::uint8_t> bytes)>;

/// Calls make(sink) and exits when TELEOP_FUZZ_WRITE_SEEDS names a folder; returns otherwise.
inline void write_seeds_if_asked(const std::function<void(const SeedSink&)>& make) {
  const char* dir = std::getenv("TELEOP_FUZZ_WRITE_SEEDS");
  if (dir == nullptr) return;
  make([dir](std::string_view name, std::span<const std::uint8_t> bytes) {
    const std::string path = std::string(dir) + "/" + std::string(name);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out) {
      std::fprintf(stderr, "cannot write seed %s\n", path.c_str());
      std::exit(1);
    }
  });
  std::exit(0);
}

/// Reads the input front to back; past its end every read gives zeros, so a short input is
/// still a whole (if dull) case.
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> in) noexcept : in_(in) {}
  [[nodiscard]] bool empty() const noexcept { return pos_ >= in_.size(); }
  [[nodiscard]] std::size_t left() const noexcept { return empty() ? 0 : in_.size() - pos_; }
  std::uint8_t u8() noexcept { return empty() ? 0 : in_[pos_++]; }
  template <class T>
  T value() noexcept {  // little-endian bytes of a T
    std::uint8_t raw[sizeof(T)]{};
    for (std::uint8_t& b : raw) b = u8();
    T v;
    __builtin_memcpy(&v, raw, sizeof(T));
    return v;
  }
  /// Up to n bytes (fewer at the end).
  std::span<const std::uint8_t> bytes(std::size_t n) noexcept {
    const std::size_t k = n < left() ? n : left();
    const auto out = in_.subspan(pos_, k);
    pos_ += k;
    return out;
  }

 private:
  std::span<const std::uint8_t> in_;
  std::size_t pos_{0};
};

}  // namespace teleop::fuzz
