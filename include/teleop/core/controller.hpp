#pragma once
// One tick of teleopd as a pure function of (parameters, state, inputs) → (outputs, new state).
// Four modes, entered by hold(), home(), jog() and follow(); every goal of every mode passes the
// same per-tick step guard:
//   hold    the goal is the position measured when hold() was called;
//   home    the goals follow a JointMove from the measured position to the home pose;
//   jog     the goals follow a JointMove of one joint by a small step (first_motion.hpp);
//   follow  the dental paper's Fig. 3, starting from the last goal (no jump):
//   X_m → [mapping] → X_s → [static compensation, Eq. 8] → X_c
//   F → [wrench filter] → [impedance, Eq. 9] → X_f          X_a = X_s + X_c + X_f   (Eq. 10)
//   X_a → [safety: force, oscillation] → IK with selection → q → [adaptive law, per joint]
//       → [safety: joint limits, NaN] → transmission → γ, profile (max on a reversal)
//   In joint space (the cable-conduit paper's single-joint test) the master drives one joint
//   directly: q = q₀ + X_m's joint displacement, the others held; mapping, Eq. 8, X_f and the IK
//   are skipped, the adaptive law and everything after it are not.
// In the reduced-speed mode every goal but a hold's is capped in joint and tool speed, and the
// motors' profile velocity with it (first_motion.hpp; lifted and set again by set_reduced_speed).
// Until a measurement has been captured there is no goal at all (kNoGoal: send nothing).
// No I/O, no allocation, no lock, no exception; the same inputs give the same bits.

#include <array>
#include <cstdint>
#include <limits>

#include <teleop/core/adaptive_backlash_compensator.hpp>
#include <teleop/core/controller_status.hpp>
#include <teleop/core/first_motion.hpp>
#include <teleop/core/impedance_filter.hpp>
#include <teleop/core/inverse_kinematics.hpp>
#include <teleop/core/joint_move.hpp>
#include <teleop/core/live_gains.hpp>
#include <teleop/core/master_slave_mapping.hpp>
#include <teleop/core/reversal_boost.hpp>
#include <teleop/core/safety_monitor.hpp>
#include <teleop/core/static_compensation.hpp>
#include <teleop/core/transmission.hpp>
#include <teleop/core/wrench_filter.hpp>

namespace teleop::core {

enum class CompensationMode : std::uint8_t {
  kNone,      ///< X_c = 0
  kStatic,    ///< Eq. 8 with the reversal boost
  kAdaptive,  ///< the per-joint adaptive law on output feedback
  kBoth,      ///< both
};

/// True for the modes that run Eq. 8.
[[nodiscard]] constexpr bool runs_static(CompensationMode m) noexcept {
  return m == CompensationMode::kStatic || m == CompensationMode::kBoth;
}

/// True for the modes that run the adaptive law.
[[nodiscard]] constexpr bool runs_adaptive(CompensationMode m) noexcept {
  return m == CompensationMode::kAdaptive || m == CompensationMode::kBoth;
}

/// What the master drives.
enum class MasterSpace : std::uint8_t {
  kCartesian,  ///< X_m's pose, through the mapping and the IK
  kJoint,      ///< one joint, by X_m's joint displacement (MasterSample::joint_rad)
};

/// The move to the home pose, in joint space; each joint is also capped by its URDF velocity.
struct HomingParams {
  double max_velocity_rad_s{0.5};       ///< joint speed limit of the move [rad/s]
  double max_acceleration_rad_s2{1.0};  ///< joint acceleration limit of the move [rad/s²]
  /// A joint farther than this from home at the start refuses the move (MoveCheck) [rad].
  double max_distance_rad{0.5};
};

enum class ControllerMode : std::uint8_t {
  kHold,    ///< goals hold the position captured by hold()
  kHome,    ///< goals follow the move planned by home()
  kFollow,  ///< goals follow the master through the pipeline
  kJog,     ///< goals follow the move planned by jog()
};

struct ControllerParams {
  double period_s{0.001};                       ///< tick period Δt, the homing move's step [s]
  HomingParams homing{};                        ///< the move to the home pose
  JogParams jog{};                              ///< the jog of one joint (homing's limits)
  ReducedSpeedParams reduced_speed{};           ///< the caps of the reduced-speed mode
  TransmissionParams transmission{};            ///< q ↔ γ
  IkSelectionWeights ik_weights{};              ///< selection cost weights
  JointVector home_q_rad{JointVector::Zero()};  ///< joints at the home (contact-zero) pose [rad]
  double max_joint_step_rad{0.01};  ///< largest joint change per tick before it is a fault [rad]
  MappingParams mapping{};          ///< master → X_s
  Eigen::Vector3d tracking_axis{Eigen::Vector3d::UnitX()};      ///< reference_m is X_s along it
  CompensationMode compensation_mode{CompensationMode::kNone};  ///< which compensation runs
  StaticCompensationParams compensation{};                      ///< Eq. 8
  ReversalBoostParams reversal{};     ///< profile velocity; the boost runs with kStatic
  WrenchFilterParams wrench{};        ///< F/T path
  bool impedance_enabled{false};      ///< X_f from Eq. 9 (else zero)
  ImpedanceParams impedance{};        ///< M, D, K per axis
  SafetyParams safety{};              ///< limits, detectors, watchdog
  AdaptiveBacklashParams adaptive{};  ///< the law, the same on every joint
  int master_joint{0};                ///< joint space: the driven joint, from 0
  MasterSpace master_space{MasterSpace::kCartesian};  ///< what the master drives
  /// The joints the law runs on (kAdaptive, kBoth); the others pass their target through.
  std::array<bool, kJointCount> adaptive_joints{true, true, true, true, true, true};
};

struct ControllerInput {
  double time_s{0.0};                                   ///< time since following started [s]
  JointVector motor_position_rad{JointVector::Zero()};  ///< measured γ' [rad]
  MasterSample master{};                                ///< X_m, stamped on time_s's clock
  Wrench sensor_W{};                                    ///< F/T reading in ft_sensor [N, N·m]
  bool wrench_fresh{false};                             ///< a new F/T reading this tick
  bool output_valid{false};  ///< output_position_rad was read this tick (a joint may still be NaN)
  /// Output feedback for the adaptive law: joint angles from the output encoder [rad] (NaN: none).
  JointVector output_position_rad{JointVector::Constant(std::numeric_limits<double>::quiet_NaN())};
};

struct ControllerOutput {
  Eigen::Isometry3d base_T_master{Eigen::Isometry3d::Identity()};       ///< X_m
  Eigen::Isometry3d base_T_tool_target{Eigen::Isometry3d::Identity()};  ///< X_s
  Eigen::Vector3d compensation_m{Eigen::Vector3d::Zero()};              ///< X_c in base_link [m]
  Vector6d impedance{Vector6d::Zero()};  ///< X_f in base_link [m × 3, rad × 3]
  Eigen::Isometry3d base_T_tool_actuated{Eigen::Isometry3d::Identity()};  ///< X_a, to the IK
  Wrench tool_W{};  ///< filtered wrench at tool0, in tool0 [N, N·m]
  /// The force at tool0 before the low-pass and deadband [N]: the force limit's (WrenchFilter).
  Eigen::Vector3d unfiltered_force_N{Eigen::Vector3d::Zero()};
  WrenchStatus wrench_status{WrenchStatus::kIdle};  ///< the wrench filter's state
  double reference_m{0.0};        ///< X_s − contact zero along tracking_axis [m]
  std::uint8_t mapping_flags{0};  ///< MappingFlag bits
  std::array<std::uint8_t, 3> compensation_case{};  ///< Eq. 8's k used per axis (1 … 4)
  std::uint8_t boosting{0};                         ///< bit j: motor j is on the reversal boost
  std::uint8_t adaptive_active{0};  ///< bit j: the law computed joint j's target this tick
  std::uint8_t reduced_speed{0};    ///< ReducedSpeedFlag bits: the mode is on, a cap limited
  JointVector q_reference_rad{JointVector::Zero()};  ///< y_r: q before the adaptive law [rad]
  JointVector q_target_rad{JointVector::Zero()};     ///< q sent: y_r, or the law's u [rad]
  JointVector adaptive_chi{JointVector::Ones()};     ///< the law's χ̂ per joint [-]
  JointVector adaptive_disturbance_rad{JointVector::Zero()};     ///< the law's D̂ per joint [rad]
  JointVector motor_goal_rad{JointVector::Zero()};               ///< γ to send (NaN: none) [rad]
  JointVector profile_velocity_rad_s{JointVector::Zero()};       ///< profile velocity, 0 = highest
  JointVector profile_acceleration_rad_s2{JointVector::Zero()};  ///< profile accel., 0 = highest
  IkStatus ik_status{IkStatus::kOk};                             ///< status of this tick's IK
  ControllerStatus status{Progress::kNoGoal};                    ///< status of this tick
};

/// Throws ParameterError (a std::invalid_argument naming the parameter) on parameters no step
/// could run with; the constructor calls it, and a config check can call it first.
void check_controller_params(const ControllerParams& params);

class Controller {
 public:
  /// Throws ParameterError on parameters no step could run with (set-up only).
  Controller(const KinematicModel& model, const ControllerParams& params);

  /// Holds the measured position from now on. The first capture is also the first goal, so it
  /// equals the present position. False (mode unchanged) if the measurement is not finite.
  bool hold(const JointVector& motor_position_rad) noexcept;
  /// Plans the homing move from the measured position to the home pose. False (mode unchanged)
  /// if the measurement is not finite.
  bool home(const JointVector& motor_position_rad) noexcept;
  /// Whether homing from the measured position is allowed: every joint within
  /// homing.max_distance_rad of home (else kTooFarFromHome, naming the farthest joint).
  [[nodiscard]] MoveCheck check_home(const JointVector& motor_position_rad) const noexcept;
  /// Whether a jog of joint (from 0) by delta_rad from the measured position is allowed.
  [[nodiscard]] MoveCheck check_jog(const JointVector& motor_position_rad, int joint,
                                    double delta_rad) const noexcept;
  /// Plans the jog of one joint by delta_rad from the measured position (check_jog first);
  /// false (mode unchanged) if check_jog refuses it.
  bool jog(const JointVector& motor_position_rad, int joint, double delta_rad) noexcept;
  /// The reduced-speed mode on or off, from the next update; a move under way keeps the limits
  /// it was planned with, and the caps on its goals follow the mode.
  void set_reduced_speed(bool on) noexcept { reduced_ = on; }
  [[nodiscard]] bool reduced_speed() const noexcept { return reduced_; }
  /// Follows the master from the last goal: the mapping anchors there, the F/T bias is taken and
  /// X_s there is Eq. 8's contact zero. False (mode unchanged) if there is no goal yet.
  bool follow() noexcept;
  /// Forgets the last goal, as before the first: nothing is sent until the next hold(), whose
  /// measurement is then the first goal again. For after the devices were re-activated (a
  /// recover()): their goal is their present position, and the step guard measures from there.
  void forget_goal() noexcept {
    has_goal_ = false;
    mode_ = ControllerMode::kHold;
  }

  ControllerStatus update(const ControllerInput& input, ControllerOutput& output) noexcept;
  /// Applies live gains between two updates, bumplessly: the impedance keeps its state, the
  /// mapping re-anchors on a scale change, the wrench filter keeps its state. Loop-safe.
  void retune(const LiveGains& gains) noexcept;

  [[nodiscard]] ControllerMode mode() const noexcept { return mode_; }
  [[nodiscard]] bool has_goal() const noexcept { return has_goal_; }
  [[nodiscard]] const Eigen::Isometry3d& base_T_tool_home() const noexcept { return home_; }
  [[nodiscard]] const InverseKinematics& ik() const noexcept { return ik_; }
  [[nodiscard]] const Transmission& transmission() const noexcept { return transmission_; }
  [[nodiscard]] const ControllerParams& params() const noexcept { return params_; }
  /// The homing move's limits: the configured ones, capped by the URDF and the step guard.
  [[nodiscard]] const JointMoveLimits& homing_limits() const noexcept { return homing_limits_; }

 private:
  void capture(const JointVector& motor_position_rad) noexcept;
  [[nodiscard]] bool plan_move(const JointVector& goal_q_rad) noexcept;
  [[nodiscard]] ControllerStatus move_step(JointVector& q) noexcept;
  [[nodiscard]] bool cap_speed(const JointVector& from, JointVector& q) const noexcept;
  [[nodiscard]] bool cap_pose(const Eigen::Isometry3d& from, Eigen::Isometry3d& x) const noexcept;
  void cap_profile(ControllerOutput& output) const noexcept;
  [[nodiscard]] ControllerStatus follow_step(const ControllerInput& input, ControllerOutput& output,
                                             JointVector& q) noexcept;
  [[nodiscard]] ControllerStatus actuate(const ControllerInput& input, ControllerOutput& output,
                                         JointVector& q) noexcept;
  void joint_space_target(const ControllerInput& input, ControllerOutput& output,
                          JointVector& q) const noexcept;
  enum class StepLimit : std::uint8_t { kWithin, kLimited, kTooFar };
  [[nodiscard]] StepLimit limit_step(JointVector& q) const noexcept;
  [[nodiscard]] ControllerStatus limited(JointVector& q, ControllerOutput& output) const noexcept;
  void adapt(const ControllerInput& input, ControllerOutput& output, JointVector& q) noexcept;
  void report_adaptive(ControllerOutput& output) const noexcept;
  ControllerStatus send(const JointVector& q, ControllerStatus status, const ControllerInput& input,
                        ControllerOutput& output) noexcept;
  ControllerStatus guard(const JointVector& q, ControllerStatus status,
                         const ControllerInput& input, ControllerOutput& output) noexcept;
  ControllerStatus finish(ControllerStatus status, ControllerOutput& output) noexcept;

  ControllerParams params_;
  InverseKinematics ik_;
  Transmission transmission_;
  MasterSlaveMapping mapping_;
  StaticCompensator compensator_;
  ReversalBoost reversal_;
  WrenchFilter wrench_;
  ImpedanceFilter impedance_;
  SafetyMonitor safety_;
  std::array<AdaptiveBacklashCompensator, kJointCount> adaptive_;
  JointVector follow_max_step_;  // a joint's largest change per tick in following [rad]
  Eigen::Isometry3d home_;
  JointMoveLimits homing_limits_;
  JointMove move_;
  JointVector lower_rad_{};  // the URDF's limits less the margin: a jog's target stays inside
  JointVector upper_rad_{};
  double reduced_joint_step_rad_{0.0};  // the reduced-speed caps per tick [rad], [m]
  double reduced_tool_step_m_{0.0};
  JointMoveOutput move_output_{};
  ControllerMode mode_{ControllerMode::kHold};
  bool has_goal_{false};
  bool reduced_{false};              // the reduced-speed mode is on
  Eigen::Isometry3d actuated_last_;  // X_a of the last tick: the frame the wrench is rotated by
  Eigen::Vector3d contact_zero_{Eigen::Vector3d::Zero()};  // X_s when following began [m]
  JointVector q_hold_{JointVector::Zero()};       // joints of the last captured measurement
  JointVector goal_hold_{JointVector::Zero()};    // the last captured measurement γ'
  JointVector q_goal_{JointVector::Zero()};       // last goal's joints: step reference and IK seed
  JointVector q_anchor_{JointVector::Zero()};     // joints when following began: the law's origin
  JointVector q_reference_{JointVector::Zero()};  // last goal's y_r: the follow path's step origin
  double joint_offset_rad_{0.0};    // joint space: the drive's re-anchoring after a hold [rad]
  bool joint_engaged_{true};        // joint space: neither disabled nor clutched last tick
  std::uint32_t joint_session_{0};  // joint space: the master's session at the last anchor
  JointVector goal_{JointVector::Zero()};  // last goal γ
};

}  // namespace teleop::core
