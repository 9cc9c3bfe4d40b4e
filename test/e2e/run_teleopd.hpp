#pragma once
// Runs the built teleopd as a user would: its own process, stdout and stderr captured.

#include <string>
#include <vector>

namespace teleop::e2e {

struct RunResult {
  int exit_code{-1};  ///< the process's exit status; 128 + signal when killed
  std::string out;    ///< stdout
  std::string err;    ///< stderr
  bool timed_out{false};
};

/// <TELEOP_BINARY_DIR>/teleopd
std::string teleopd_path();

/// Where the child's stdout goes, and the limits it runs under.
struct ChildSetup {
  enum class Stdout {
    kCaptured,     ///< a file, read back into RunResult::out
    kClosed,       ///< fd 1 closed (`>&-`)
    kDevFull,      ///< /dev/full: every write fails with ENOSPC
    kPipeNoReader  ///< a pipe whose read end is closed: every write fails with EPIPE
  };
  Stdout out{Stdout::kCaptured};
  bool close_stdin_and_stderr{false};  ///< also `<&- 2>&-`
  long file_size_limit{-1};            ///< RLIMIT_FSIZE [bytes] in the child; -1 = none
};

/// A started teleopd; wait() collects it.
class Process {
 public:
  /// program: the executable ("" = teleopd); working_dir: the child's ("" = the test's).
  explicit Process(const std::vector<std::string>& args, const ChildSetup& setup = {},
                   const std::string& program = "", const std::string& working_dir = "");
  ~Process();  ///< kills and reaps the child if still running
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  void signal(int signo) const;
  /// The file the child's stdout goes to (kCaptured), readable while it runs.
  [[nodiscard]] const std::string& stdout_path() const { return out_path_; }
  /// The file the child's stderr goes to, readable while it runs.
  [[nodiscard]] const std::string& stderr_path() const { return err_path_; }
  /// Waits up to timeout_s; a child still running then is killed (timed_out = true).
  RunResult wait(double timeout_s);

 private:
  int pid_{-1};
  std::string dir_;
  std::string out_path_;
  std::string err_path_;
  bool reaped_{false};
};

/// Runs teleopd with args to its end (at most timeout_s).
RunResult run_teleopd(const std::vector<std::string>& args, double timeout_s = 60.0,
                      const ChildSetup& setup = {});

std::string read_file(const std::string& path);
/// A fresh folder for one test's files (the caller removes it).
std::string make_temp_dir();

}  // namespace teleop::e2e
