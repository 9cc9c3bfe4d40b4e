// Which of the papers' scores a run gets, from its config (experiment_scoring.hpp).

#include <memory>

#include <teleop/app/report/boost_section.hpp>
#include <teleop/app/report/compliance_statistics.hpp>
#include <teleop/app/report/contact_section.hpp>
#include <teleop/app/report/experiment_scoring.hpp>
#include <teleop/app/report/joint_tracking_statistics.hpp>
#include <teleop/app/report/tracking_section.hpp>

namespace teleop::app {

namespace {

/// The joint-space run (summary section joint_tracking).
void score_joint_tracking(const Config& c, std::uint8_t following_state, RunScoring& scoring) {
  JointTrackingParams p;
  p.joint = c.master.joint - 1;
  p.settle_s = c.hardware.plant.tracking.settle_s;
  if (c.hardware.plant.configuration_change.enabled) {
    // Scored from the end of the move: the bend is the new one from there on.
    const PlantConfigurationChange& change = c.hardware.plant.configuration_change;
    p.change_s = change.time_s + change.duration_s;
  }
  auto stats = std::make_shared<JointTrackingStatistics>(p);
  scoring.sections.emplace_back([stats] { return joint_tracking_section(stats->compute()); });
  const auto j = static_cast<Eigen::Index>(p.joint);
  scoring.observer = [stats, j, following_state](const io::TelemetrySample& sample) {
    if (sample.state != following_state) return;
    stats->add(sample.time_s, sample.q_reference_rad[j], sample.q_true_rad[j]);
  };
}

}  // namespace

RunScoring experiment_scoring(const Config& c, std::uint8_t following_state) {
  RunScoring scoring;
  // A simulated run with a moving reference is scored against the plant's ground truth, off
  // the loop thread: the log's writer hands each sample to the statistics.
  const bool scored = c.hardware.motors.driver == MotorDriver::kSim &&
                      c.hardware.plant.tracking.enabled &&
                      c.reference.waveform != core::Waveform::kHold;
  if (!scored) return scoring;
  if (c.master.space == core::MasterSpace::kJoint) {
    score_joint_tracking(c, following_state, scoring);
    return scoring;
  }
  auto tracking = std::make_shared<TrackingStatistics>(
      c.reference.base_axis, c.reference.angular_frequency_rad_s,
      c.hardware.plant.tracking.motion_threshold_m, c.reference.amplitude_m);
  // The impedance runs are also scored for compliance (Fig. 7(e-f)).
  std::shared_ptr<ComplianceStatistics> compliance;
  if (c.impedance.enabled) {
    compliance = std::make_shared<ComplianceStatistics>(c.reference.base_axis,
                                                        c.reference.angular_frequency_rad_s);
    scoring.sections.emplace_back(
        [compliance] { return compliance_section(compliance->compute()); });
  }
  // A run with the reversal boost says how often it acted.
  std::shared_ptr<BoostCount> boost;
  if (core::runs_static(c.compensation.mode) && c.compensation.reversal.enabled) {
    boost = std::make_shared<BoostCount>();
    scoring.sections.emplace_back([boost] { return boost_section(*boost); });
  }
  // A run against the linear encoder says whether the tool ever left its plunger.
  std::shared_ptr<EncoderContact> contact;
  if (c.hardware.plant.environment.kind == hw::sim::EnvironmentKind::kLinearEncoder) {
    contact = std::make_shared<EncoderContact>(c.hardware.plant.environment.base_axis);
    scoring.sections.emplace_back([contact] { return contact_section(*contact); });
  }
  scoring.observer = [tracking, compliance, boost, contact,
                      following_state](const io::TelemetrySample& sample) {
    const bool following = sample.state == following_state;
    if (contact) {
      contact->add(sample.time_s, sample.base_p_tool_true_m, sample.base_p_plunger_true_m,
                   following);
    }
    // The paper's "measured" is the linear encoder's reading, not the tool itself.
    tracking->add(sample.time_s, sample.reference_m, sample.base_p_plunger_true_m, following);
    if (boost) boost->add(sample.boosting, following);
    if (compliance && following) {
      compliance->add(sample.time_s, sample.reference_m, sample.base_p_plunger_true_m,
                      sample.environment_force_N);
    }
  };
  scoring.sections.emplace_back([tracking] { return tracking_section(tracking->compute()); });
  return scoring;
}

}  // namespace teleop::app
