// The serial port over a real pseudo-terminal: raw mode at standard and non-standard rates,
// exclusive open, bytes through both ways, and the latency-timer warning with its fix.

#include <array>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include <teleop/hw/dynamixel/serial_port.hpp>
#include <teleop/hw/hardware_error.hpp>

namespace teleop::hw::dynamixel {
namespace {

class Pty {
 public:
  Pty() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    EXPECT_GE(master_, 0);
    ::grantpt(master_);
    ::unlockpt(master_);
    std::array<char, 128> name{};
    ::ptsname_r(master_, name.data(), name.size());
    path_ = name.data();
  }
  ~Pty() { ::close(master_); }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;
  Pty(Pty&&) = delete;
  Pty& operator=(Pty&&) = delete;
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] int master() const { return master_; }

 private:
  int master_{-1};
  std::string path_;
};

TEST(SerialPort, OpensRawAtStandardAndNonStandardRates) {
  for (const int baud : {57600, 1000000, 3000000, 4000000, 4500000, 1234567}) {
    Pty pty;
    SerialPort port({pty.path(), baud, "/nonexistent"});
    EXPECT_EQ(port.baud(), baud);
    // Raw: bytes that a cooked tty would eat (^C, ^D, CR, DEL) pass unchanged both ways.
    const std::array<std::uint8_t, 6> bytes{0x03, 0x04, 0x0D, 0x7F, 0xFF, 0x00};
    ASSERT_TRUE(port.write_all(bytes, monotonic_s() + 1.0));
    std::array<std::uint8_t, 16> got{};
    ssize_t n = 0;
    for (int i = 0; i < 100 && n < 6; ++i) {
      const ssize_t r =
          ::read(pty.master(), got.data() + n, got.size() - static_cast<std::size_t>(n));
      if (r > 0) n += r;
      ::usleep(1000);
    }
    ASSERT_EQ(n, 6) << baud;
    EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), got.begin())) << baud;
    ASSERT_EQ(::write(pty.master(), bytes.data(), bytes.size()), 6);
    std::array<std::uint8_t, 16> back{};
    std::size_t total = 0;
    while (total < 6) {
      const long r = port.read_some(std::span(back).subspan(total), monotonic_s() + 1.0);
      ASSERT_GT(r, 0);
      total += static_cast<std::size_t>(r);
    }
    EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), back.begin())) << "no echo, no mapping";
  }
}

TEST(SerialPort, ReadTimesOutAtItsDeadline) {
  Pty pty;
  SerialPort port({pty.path(), 4000000, "/nonexistent"});
  std::array<std::uint8_t, 4> buf{};
  const double deadline = monotonic_s() + 0.01;
  EXPECT_EQ(port.read_some(buf, deadline), 0);
  EXPECT_GE(monotonic_s(), deadline);
}

TEST(SerialPort, BytesWaitingAtAPassedDeadlineAreReadNotDropped) {
  // A reply that lands as the deadline passes belongs to this request; reported as a timeout, its
  // bytes would be left for the next request to trip over.
  Pty pty;
  SerialPort port({pty.path(), 4000000, "/nonexistent"});
  const std::array<std::uint8_t, 3> bytes{0xFF, 0xFF, 0xFD};
  ASSERT_EQ(::write(pty.master(), bytes.data(), bytes.size()), 3);
  ::usleep(2000);  // the pty has moved them to the slave side
  std::array<std::uint8_t, 8> buf{};
  EXPECT_EQ(port.read_some(buf, monotonic_s() - 1.0), 3);
}

TEST(SerialPort, IsExclusive) {
  if (::geteuid() == 0) {
    GTEST_SKIP() << "TIOCEXCL does not stop root (CAP_SYS_ADMIN); run as a user to test it";
  }
  Pty pty;
  SerialPort first({pty.path(), 4000000, "/nonexistent"});
  EXPECT_THROW(SerialPort({pty.path(), 4000000, "/nonexistent"}), HardwareError);
}

TEST(SerialPort, MissingDeviceNamesTheKey) {
  try {
    SerialPort port({"/dev/ttyUSB-teleop-missing", 4000000, "/sys"});
    FAIL();
  } catch (const HardwareError& e) {
    EXPECT_NE(std::string(e.what()).find("hardware.motors.port: /dev/ttyUSB-teleop-missing"),
              std::string::npos);
  }
}

TEST(SerialPort, WarnsWithTheFixWhenTheLatencyTimerIsNotOneMillisecond) {
  Pty pty;
  const std::string name = std::filesystem::path(pty.path()).filename();
  const auto root =
      std::filesystem::temp_directory_path() / ("teleop-sysfs-" + std::to_string(::getpid()));
  const auto dir = root / "bus" / "usb-serial" / "devices" / name;
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "latency_timer") << "16\n";
  {
    SerialPort port({pty.path(), 4000000, root.string()});
    ASSERT_EQ(port.latency_timer_ms(), 16);
    ASSERT_EQ(port.warnings().size(), 1U);
    EXPECT_NE(port.warnings()[0].find("16 ms"), std::string::npos);
    EXPECT_NE(port.warnings()[0].find("echo 1 | sudo tee"), std::string::npos);
  }
  std::ofstream(dir / "latency_timer") << "1\n";
  {
    SerialPort port({pty.path(), 4000000, root.string()});
    EXPECT_EQ(port.latency_timer_ms(), 1);
    EXPECT_TRUE(port.warnings().empty());
  }
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace teleop::hw::dynamixel
