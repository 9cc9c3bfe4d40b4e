#pragma once
// What drives rig-sim's motors and sensor: the tendon-sheath plant (the same simulation as
// teleopd's driver: sim), or a script (motors that follow their goals or a sine, a set wrench).

#include <cstdint>
#include <memory>

#include <teleop/core/types.hpp>
#include <teleop/hw/motor_set.hpp>
#include <teleop/hw/sim/tendon_sheath_plant.hpp>

namespace teleop::hw::rigsim {

class RigPlant {
 public:
  virtual ~RigPlant() = default;
  RigPlant() = default;
  RigPlant(const RigPlant&) = delete;
  RigPlant& operator=(const RigPlant&) = delete;
  RigPlant(RigPlant&&) = delete;
  RigPlant& operator=(RigPlant&&) = delete;

  virtual void command(const hw::MotorCommand& command) noexcept = 0;
  virtual void step(double dt_s) noexcept = 0;
  virtual void motor_state(hw::MotorState& state) const noexcept = 0;
  /// The sensor's newest wrench (sensor frame) and its status word.
  virtual Wrench wrench(std::uint32_t& status) noexcept = 0;
  /// The bias command: zero at the current load.
  virtual void tare() noexcept = 0;
};

/// The cable plant of the simulated arm (motors, tendons, environment, mini45).
class TendonPlant final : public RigPlant {
 public:
  TendonPlant(const core::KinematicModel& model, const hw::sim::TendonSheathPlantParams& params);
  void command(const hw::MotorCommand& command) noexcept override { plant_.command(command); }
  void step(double dt_s) noexcept override { plant_.step(dt_s); }
  void motor_state(hw::MotorState& state) const noexcept override { plant_.motor_state(state); }
  Wrench wrench(std::uint32_t& status) noexcept override;
  void tare() noexcept override { plant_.ft_sensor().tare(); }

 private:
  hw::sim::TendonSheathPlant plant_;
  hw::FtReading last_{};
};

struct ScriptParams {
  bool sine{false};               ///< false: each motor is where its goal is, after a lag
  double amplitude_rad{0.2};      ///< sine amplitude about the start [rad]
  double frequency_hz{0.5};       ///< sine frequency [Hz]
  double time_constant_s{0.005};  ///< the follower's first-order lag [s]
  JointVector start_rad{JointVector::Zero()};  ///< motor positions at start [rad]
  Vector6d wrench{Vector6d::Zero()};           ///< Fxyz [N] Txyz [N·m]
  double wrench_frequency_hz{0.0};             ///< > 0: the wrench is scaled by sin(2πft)
};

class ScriptedPlant final : public RigPlant {
 public:
  explicit ScriptedPlant(const ScriptParams& params);
  void command(const hw::MotorCommand& command) noexcept override { goal_ = command; }
  void step(double dt_s) noexcept override;
  void motor_state(hw::MotorState& state) const noexcept override { state = state_; }
  Wrench wrench(std::uint32_t& status) noexcept override;
  void tare() noexcept override;

 private:
  ScriptParams params_;
  hw::MotorCommand goal_{};
  hw::MotorState state_{};
  double time_s_{0.0};
  Vector6d tare_{Vector6d::Zero()};
};

}  // namespace teleop::hw::rigsim
