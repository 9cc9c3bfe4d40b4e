#include <cmath>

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
      : plant_(plant), params_(params), joint_model_(params) {}
  void configure() override {}
  void activate() override { active_ = true; }
  void deactivate() noexcept override { active_ = false; }
  HwResult read(OutputEncoderReading& reading) noexcept override {
    if (!active_) return HwResult::kNotActive;
    const PlantTruth& t = plant_.truth();
    const bool fresh = t.time_s != stamp_;  // one new reading per plant step
    if (params_.joints && fresh) {
      // A new sample draws new noise; a second read of the same step returns the same counts.
      for (int i = 0; i < kJointCount; ++i)
        joint_rad_[i] = joint_model_.joint_reading_rad(t.q_rad[i]);
    }
    if (params_.joints) reading.joint_position_rad = joint_rad_;
    if (params_.linear) {
      // The plunger's reading, zeroed where the tool rested at start: the paper's first contact.
      const double x = plant_.environment().axis().dot(t.base_p_plunger_m - t.base_p_tool_rest_m);
      reading.linear_position_m = round_to(x, params_.linear_resolution_m);
    }
    reading.fresh = fresh;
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
  OutputEncoderModel joint_model_;
  JointVector joint_rad_{JointVector::Zero()};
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
