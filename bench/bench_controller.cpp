// The controller's whole follow step (Fig. 3): mapping from the reference master, Eq. 8 with the
// reversal boost, the wrench path (tare, gravity, adjoint, low-pass, deadband), the impedance,
// the safety monitor, the 6-DOF IK with selection and the transmission. Goal: at most 5 µs
// median and 20 µs at the 99.9th percentile; the counters p50_us, p99_us and p999_us give them,
// timed per step (the allocation-free claim is tested in teleop_app_tests' TickAllocation).
//
// A percentile of single steps on a shared machine mixes the code's cost with the machine's
// (a preempted step costs a time slice). BM_ControllerFullStepMinOfRepetitions tells them apart:
// it replays the same steps (the same inputs from a fresh controller) several times and keeps,
// per step, the fastest of its repetitions. A step that is slow every time (a slow path in the
// code) stays slow in that minimum; a step slowed by preemption does not.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <teleop/core/controller.hpp>
#include <teleop/core/reference_master.hpp>
#include <teleop/model/urdf_loader.hpp>

namespace {

using teleop::JointVector;
namespace core = teleop::core;

// The step with every stage on, fed as a follow run is: master sample, a slowly varying contact
// force, motors that reach their goals.
class FullStep {
 public:
  FullStep()
      : model_(teleop::model::load_urdf(std::string(TELEOP_SOURCE_DIR) +
                                        "/urdf/dental_asymmetric.urdf")),
        params_(params()),
        master_(reference()) {
    restart();
  }

  // A fresh controller, following from home (set-up: allocates).
  void restart() {
    controller_ = std::make_unique<core::Controller>(model_, params_);
    const JointVector gamma0 = controller_->transmission().motor_from_joint(params_.home_q_rad);
    controller_->hold(gamma0);
    controller_->follow();
    in_ = core::ControllerInput{};
    in_.motor_position_rad = gamma0;
    in_.wrench_fresh = true;
  }

  // Step k: the inputs outside, the controller's update() timed [µs].
  double step(std::uint64_t k) {
    const double t = static_cast<double>(k) * params_.period_s;
    in_.time_s = t;
    master_.read(t, in_.master);
    in_.sensor_W.force_N =
        Eigen::Vector3d(0.01 * std::sin(7.0 * t), 0.0, 0.5 + 0.3 * std::sin(0.5 * t));
    in_.output_position_rad = controller_->transmission().joint_from_motor(in_.motor_position_rad);
    in_.output_valid = true;  // the adaptive law runs only on a fresh output reading
    const auto start = std::chrono::steady_clock::now();
    controller_->update(in_, out_);
    const auto end = std::chrono::steady_clock::now();
    in_.motor_position_rad = out_.motor_goal_rad;
    benchmark::DoNotOptimize(out_.motor_goal_rad.data());
    return std::chrono::duration<double, std::micro>(end - start).count();
  }

  [[nodiscard]] bool ran() const { return out_.status == core::Progress::kOk; }

 private:
  static core::ControllerParams params() {
    core::ControllerParams p;
    p.home_q_rad << 0.0, 0.0, 0.0, 0.0, 0.6981317007977318, 0.0;
    p.transmission.ratio.setConstant(2.0);
    // Both compensations: the static one with its boost and the adaptive slot on output feedback.
    p.compensation_mode = core::CompensationMode::kBoth;
    // Eq. 8 on all three axes (z down, the default, plus x and y): the step's largest cost.
    p.compensation.axes[0].enabled = true;
    p.compensation.axes[1].enabled = true;
    p.reversal.enabled = true;
    p.reversal.profile_velocity_rad_s = 0.3;  // a finite normal profile, else the boost is refused
    p.impedance_enabled = true;
    p.impedance.axis_enabled = {true, true, true, false, false, false};
    p.wrench.tool_mass_kg = 0.05;
    return p;
  }
  static core::ReferenceParams reference() {
    core::ReferenceParams r;
    r.waveform = core::Waveform::kSine;
    r.amplitude_m = 0.005;
    r.angular_frequency_rad_s = 0.5;
    r.base_axis = -Eigen::Vector3d::UnitZ();
    return r;
  }

  core::KinematicModel model_;
  core::ControllerParams params_;
  core::ReferenceMaster master_;
  std::unique_ptr<core::Controller> controller_;
  core::ControllerInput in_;
  core::ControllerOutput out_;
};

// p50_us, p99_us, p999_us of the sorted step times.
void report_percentiles(benchmark::State& state, std::vector<double>& us) {
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  const auto at = [&](std::size_t per_mille) {
    return us[std::min(us.size() - 1, us.size() * per_mille / 1000)];
  };
  state.counters["p50_us"] = at(500);
  state.counters["p99_us"] = at(990);
  state.counters["p999_us"] = at(999);
}

void BM_ControllerFullStep(benchmark::State& state) {
  FullStep step;
  std::vector<double> us;
  us.reserve(1 << 20);
  std::uint64_t k = 0;
  for (auto _ : state) {
    const double t = step.step(k++);
    if (us.size() < us.capacity()) us.push_back(t);
  }
  report_percentiles(state, us);
  if (!step.ran()) state.SkipWithError("the step did not run");
}
BENCHMARK(BM_ControllerFullStep);

// range(0) steps (20 s of follow at 1 kHz by default: one and a half periods of the sine, so
// both reversals), range(1) repetitions of them; per step the fastest repetition.
void BM_ControllerFullStepMinOfRepetitions(benchmark::State& state) {
  const auto steps = static_cast<std::size_t>(state.range(0));
  const auto repetitions = static_cast<int>(state.range(1));
  FullStep step;
  std::vector<double> fastest(steps);
  for (auto _ : state) {
    std::fill(fastest.begin(), fastest.end(), 1e300);
    for (int r = 0; r < repetitions; ++r) {
      step.restart();
      for (std::size_t k = 0; k < steps; ++k) fastest[k] = std::min(fastest[k], step.step(k));
    }
  }
  report_percentiles(state, fastest);
  state.counters["max_us"] = fastest.back();
  if (!step.ran()) state.SkipWithError("the step did not run");
}
BENCHMARK(BM_ControllerFullStepMinOfRepetitions)
    ->Args({20000, 20})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// The machine's part alone: a loop that only reads the clock, timed for a second. Every gap
// between two readings longer than kGap_us is time the thread did not run (an interrupt, the
// hypervisor, another task). gaps_per_s of them, of median gap_p50_us, hit a step of t µs with
// a probability of about gaps_per_s·t·1e-6; above 1e-3 the step's p99.9 is such a gap.
void BM_MachineInterruptions(benchmark::State& state) {
  constexpr double kGap_us = 5.0;
  using Clock = std::chrono::steady_clock;
  std::vector<double> gaps;
  gaps.reserve(1 << 16);
  double seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    auto before = t0;
    for (auto now = t0; now - t0 < std::chrono::seconds(1); before = now) {
      now = Clock::now();
      const double gap = std::chrono::duration<double, std::micro>(now - before).count();
      if (gap > kGap_us && gaps.size() < gaps.capacity()) gaps.push_back(gap);
    }
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  std::sort(gaps.begin(), gaps.end());
  state.counters["gaps_per_s"] = static_cast<double>(gaps.size()) / seconds;
  state.counters["gap_p50_us"] = gaps.empty() ? 0.0 : gaps[gaps.size() / 2];
  state.counters["gap_p90_us"] = gaps.empty() ? 0.0 : gaps[gaps.size() * 9 / 10];
}
BENCHMARK(BM_MachineInterruptions)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
