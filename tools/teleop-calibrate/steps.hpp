#pragma once
// The three steps of a rig's zero calibration (docs/bench-bringup.md), each over ArmAtRest with
// torque off: watch (read-only, live), zero (the arm held at its zero pose: the offsets) and
// direction (each joint moved by hand in its positive direction: the signs).

#include <atomic>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include <teleop/app/config/config.hpp>
#include <teleop/core/kinematic_model.hpp>

namespace teleop::calibrate {

/// A step that ran but found the rig not as asked (moved while zeroing, no move, a wrong sign
/// under --check): exit 1 with its line.
class StepFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StepOptions {
  std::string config_path;       ///< --config, for the commands the steps print
  std::string calibration_path;  ///< --calibration (the file zero wrote), "" = none
  std::string output;            ///< where zero and direction write the calibration
  bool yes{false};               ///< no waiting for Enter (tests, scripts)
  double period_s{0.2};          ///< watch: between readings [s]
  double duration_s{0.0};        ///< watch: stop after [s], 0 = until Ctrl-C
  int count{0};                  ///< watch: stop after this many readings, 0 = no limit
  int samples{10};               ///< zero: readings averaged
  double min_angle_rad{0.05};    ///< direction: the smallest joint move taken as a move [rad]
  double timeout_s{60.0};        ///< direction: per joint [s]
  bool check_only{false};        ///< direction: compare only, write nothing, exit 1 on a mismatch
  std::vector<int> joints;       ///< direction: which joints (1-based), empty = all
};

struct StepContext {
  app::Config& config;                ///< the config with the calibration layered on it
  const core::KinematicModel& model;  ///< its URDF
  const StepOptions& options;
  const std::atomic<bool>& stop;  ///< Ctrl-C
  std::ostream& out;
};

void watch(StepContext& c);
void zero(StepContext& c);
void direction(StepContext& c);

}  // namespace teleop::calibrate
