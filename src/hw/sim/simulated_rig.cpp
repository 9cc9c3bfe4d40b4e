#include <cmath>
#include <numbers>

#include <teleop/hw/sim/simulated_rig.hpp>

namespace teleop::hw::sim {

class SimulatedRig::Motors final : public MotorSet {
 public:
  explicit Motors(TendonSheathPlant& plant) : plant_(plant) {}
  void configure() override {}
  void activate() override {
    active_ = true;
    // Torque on with goal = present position, as the real driver does.
    MotorState s;
    plant_.motor_state(s);
    MotorCommand hold;
    hold.goal_position_rad = s.position_rad;
    plant_.command(hold);
  }
  void deactivate() noexcept override { active_ = false; }
  HwResult read(MotorState& state) noexcept override {
    if (!active_) return HwResult::kNotActive;
    plant_.motor_state(state);
    return HwResult::kOk;
  }
  HwResult write(const MotorCommand& command) noexcept override {
    if (!active_) return HwResult::kNotActive;
    plant_.command(command);
    return HwResult::kOk;
  }

 private:
  TendonSheathPlant& plant_;
  bool active_{false};
};

class SimulatedRig::FtSensor final : public ForceTorqueSensor {
 public:
  explicit FtSensor(TendonSheathPlant& plant) : plant_(plant) {}
  void configure() override {}
  void activate() override { active_ = true; }
  void deactivate() noexcept override { active_ = false; }
  HwResult read(FtReading& reading) noexcept override {
    if (!active_) return HwResult::kNotActive;
    reading = plant_.ft_sensor().take();
    return HwResult::kOk;
  }
  HwResult bias() noexcept override {
    plant_.ft_sensor().tare();
    return HwResult::kOk;
  }

 private:
  TendonSheathPlant& plant_;
  bool active_{false};
};

class SimulatedRig::Encoder final : public OutputEncoder {
 public:
  Encoder(const TendonSheathPlant& plant, const OutputEncoderParams& params)
      : plant_(plant), params_(params) {}
  void configure() override {}
  void activate() override { active_ = true; }
  void deactivate() noexcept override { active_ = false; }
  HwResult read(OutputEncoderReading& reading) noexcept override {
    if (!active_) return HwResult::kNotActive;
    const PlantTruth& t = plant_.truth();
    if (params_.joints) {
      const double tick = 2.0 * std::numbers::pi / params_.joint_ticks_per_turn;
      for (int i = 0; i < kJointCount; ++i)
        reading.joint_position_rad[i] = round_to(t.q_rad[i], tick);
    }
    if (params_.linear) {
      // Zeroed where the tool rested at start: the paper's first contact.
      const double x = plant_.environment().axis().dot(t.base_p_tool_m - t.base_p_tool_rest_m);
      reading.linear_position_m = round_to(x, params_.linear_resolution_m);
    }
    reading.fresh = t.time_s != stamp_;  // one new reading per plant step
    if (reading.fresh) ++sequence_;
    stamp_ = t.time_s;
    reading.stamp_s = t.time_s;
    reading.sequence = sequence_;
    return HwResult::kOk;
  }

 private:
  static double round_to(double v, double step) noexcept {
    return step > 0.0 ? std::round(v / step) * step : v;
  }
  const TendonSheathPlant& plant_;
  OutputEncoderParams params_;
  bool active_{false};
  double stamp_{-1.0};
  std::uint32_t sequence_{0};
};

SimulatedRig::SimulatedRig(const core::KinematicModel& model, const TendonSheathPlantParams& params,
                           const std::optional<OutputEncoderParams>& encoder)
    : plant_(model, params),
      motors_(std::make_unique<Motors>(plant_)),
      ft_(std::make_unique<FtSensor>(plant_)) {
  if (encoder) encoder_ = std::make_unique<Encoder>(plant_, *encoder);
}

SimulatedRig::~SimulatedRig() = default;

void SimulatedRig::step(double dt_s) noexcept {
  plant_.step(dt_s);
}
MotorSet& SimulatedRig::motors() noexcept {
  return *motors_;
}
ForceTorqueSensor& SimulatedRig::ft_sensor() noexcept {
  return *ft_;
}
OutputEncoder* SimulatedRig::output_encoder() noexcept {
  return encoder_.get();
}

}  // namespace teleop::hw::sim
