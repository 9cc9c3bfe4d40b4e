#pragma once
// A recorded master motion as a CSV file, one sample a row after a header line:
//   time_s,x_m,y_m,z_m,qx,qy,qz,qw,clutch[,buttons]
// time from 0 and increasing [s], the master's position [m] and a unit quaternion, clutch 0/1,
// buttons an optional unsigned bit mask (bit 1: the enable button); '#' lines are comments.
// teleopd replays it (master.source: replay) and `teleopctl master --replay` publishes it: both
// read it here, so the two take the same files.

#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include <teleop/core/master_source.hpp>

namespace teleop::io {

/// The first bad row: what() is "FILE:LINE: reason (got ROW)".
class ReplayCsvError : public std::runtime_error {
 public:
  ReplayCsvError(std::string where, std::string reason, std::string got);
  [[nodiscard]] const std::string& where() const noexcept { return where_; }    ///< FILE:LINE
  [[nodiscard]] const std::string& reason() const noexcept { return reason_; }  ///< what is wrong
  [[nodiscard]] const std::string& got() const noexcept { return got_; }        ///< the cell or row

 private:
  std::string where_;
  std::string reason_;
  std::string got_;
};

/// The samples of a replay CSV named `name` (for the errors); throws ReplayCsvError naming the
/// file and line of the first bad row (or the file alone when it holds no sample).
[[nodiscard]] std::vector<core::MasterSample> read_replay_csv(std::istream& in,
                                                              const std::string& name);

}  // namespace teleop::io
