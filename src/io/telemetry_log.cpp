#include <array>
#include <chrono>
#include <stdexcept>
#include <utility>

#include <teleop/io/telemetry_columns.hpp>
#include <teleop/io/telemetry_log.hpp>

namespace teleop::io {

namespace {
constexpr auto kIdleSleep = std::chrono::milliseconds(2);      // poll period when the ring is empty
constexpr auto kFlushPeriod = std::chrono::milliseconds(500);  // bounded loss on a crash
constexpr std::size_t kFileBufferBytes = 1U << 20U;
}  // namespace

TelemetryLog::TelemetryLog(const std::string& path) : TelemetryLog(path, Observer{}) {}

TelemetryLog::TelemetryLog(std::string path, Observer observer, Overflow overflow)
    : path_(std::move(path)),
      observer_(std::move(observer)),
      overflow_(overflow),
      ring_(std::make_unique<Ring>()) {
  if (!path_.empty()) {
    file_ = std::fopen(path_.c_str(), "w");
    if (file_ == nullptr) {
      throw std::runtime_error("cannot open telemetry log '" + path_ + "' for writing");
    }
    std::setvbuf(file_, nullptr, _IOFBF, kFileBufferBytes);
  }
}

TelemetryLog::~TelemetryLog() {
  try {
    stop_and_flush();
  } catch (...) {  // a destructor must not throw; the write error was reportable by stop_and_flush
  }
  if (file_ != nullptr) std::fclose(file_);
}

void TelemetryLog::start() {
  if (started_) throw std::logic_error("TelemetryLog::start() called twice");
  started_ = true;
  if (file_ != nullptr) {
    const std::string header = telemetry_csv_header() + '\n';
    if (std::fwrite(header.data(), 1, header.size(), file_) != header.size()) {
      throw std::runtime_error("cannot write telemetry log '" + path_ + "'");
    }
  }
  writer_ = std::thread([this] { writer_main(); });
}

bool TelemetryLog::push(const TelemetrySample& sample) noexcept {
  while (!ring_->try_push(sample)) {
    if (overflow_ == Overflow::kDropAndCount) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    std::this_thread::yield();
  }
  return true;
}

void TelemetryLog::consume(const TelemetrySample& sample) noexcept {
  if (file_ != nullptr && !write_failed_) {
    std::array<char, kTelemetryRowMaxBytes> row{};
    const std::size_t bytes = format_telemetry_row(sample, row.data(), row.size());
    if (bytes == 0 || std::fwrite(row.data(), 1, bytes, file_) != bytes) write_failed_ = true;
  }
  if (observer_) {
    try {
      observer_(sample);
    } catch (...) {  // an observer's failure must not end the writer (and lose the log)
    }
  }
  written_.fetch_add(1, std::memory_order_relaxed);
}

void TelemetryLog::writer_main() noexcept {
  TelemetrySample sample;
  auto last_flush = std::chrono::steady_clock::now();
  for (;;) {
    // Read the flag before draining: everything pushed before stop was requested is written.
    const bool stopping = stop_.load(std::memory_order_acquire);
    bool any = false;
    while (ring_->try_pop(sample)) {
      consume(sample);
      any = true;
    }
    if (stopping) break;
    const auto now = std::chrono::steady_clock::now();
    if (file_ != nullptr && now - last_flush >= kFlushPeriod) {
      std::fflush(file_);
      last_flush = now;
    }
    if (!any) std::this_thread::sleep_for(kIdleSleep);
  }
}

void TelemetryLog::stop_and_flush() {
  if (stopped_) return;
  stopped_ = true;
  if (started_) {
    stop_.store(true, std::memory_order_release);
    if (writer_.joinable()) writer_.join();
  }
  if (file_ != nullptr) {
    const bool flush_failed = std::fflush(file_) != 0;
    const bool close_failed = std::fclose(file_) != 0;
    file_ = nullptr;
    if (write_failed_ || flush_failed || close_failed) {
      throw std::runtime_error("writing telemetry log '" + path_ + "' failed");
    }
  }
}

}  // namespace teleop::io
