#pragma once
// The devices the daemon drives, chosen by config (hardware.motors.driver, hardware.ft.driver),
// behind the abstract MotorSet and ForceTorqueSensor. The interfaces are non-owning views so
// that one object may serve several (a simulated plant is the motors and the sensor at once);
// `owned` keeps whatever they point into alive.

#include <memory>
#include <vector>

#include <teleop/app/config.hpp>
#include <teleop/hw/force_torque_sensor.hpp>
#include <teleop/hw/motor_set.hpp>
#include <teleop/hw/output_encoder.hpp>
#include <teleop/hw/sim/simulated_device.hpp>
#include <teleop/hw/sim/tendon_sheath_plant.hpp>

namespace teleop::app {

class Hardware {
 public:
  Hardware() = default;
  ~Hardware();  ///< stop() with the configured torque-off, if still active
  Hardware(const Hardware&) = delete;
  Hardware& operator=(const Hardware&) = delete;
  Hardware(Hardware&&) = delete;
  Hardware& operator=(Hardware&&) = delete;

  /// configure() then activate() both devices; HardwareError propagates (exit 3).
  void start();
  /// The end of a run, also on an exception: the motors keep their last goal (hold) and, when
  /// torque_off, lose torque; the sensor stops streaming. Idempotent.
  void stop(bool torque_off) noexcept;

  hw::MotorSet* motors{nullptr};       ///< the joint motors (a view)
  hw::ForceTorqueSensor* ft{nullptr};  ///< the wrist F/T sensor (a view)
  /// An encoder on the arm's output: only when configured (hardware.plant.output_encoder).
  hw::OutputEncoder* output_encoder{nullptr};
  /// A simulated plant's ground truth, for the log and the summary only; null on real hardware.
  const hw::sim::PlantTruth* plant_truth{nullptr};
  std::vector<hw::sim::SimulatedDevice*> simulated;  ///< stepped after write(), in this order
  std::vector<std::shared_ptr<void>> owned;          ///< what the views point into
  bool torque_off_on_stop{true};                     ///< used by the destructor's stop()

 private:
  bool active_{false};
};

/// Builds the configured devices (not yet started). A driver this build does not have throws
/// hw::HardwareError naming the key (exit 3).
/// The simulated plant (motors.driver: sim) needs the arm's model for its FK and Jacobian.
[[nodiscard]] std::unique_ptr<Hardware> make_hardware(const Config& config,
                                                      const core::KinematicModel& model);

}  // namespace teleop::app
