// The daemon's whole tick on the shipped experiment's configuration (cable plant, mini45 model,
// telemetry push) allocates nothing: the loop-thread promise, checked on the production path.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <teleop/app/config.hpp>
#include <teleop/app/hardware.hpp>
#include <teleop/app/live_tuning.hpp>
#include <teleop/app/master_input.hpp>
#include <teleop/app/teleop_tick.hpp>
#include <teleop/io/telemetry_log.hpp>
#include <teleop/model/urdf_loader.hpp>

#include "../support/allocation_probe.hpp"

namespace teleop::app {
namespace {

TEST(TickAllocation, PlantTickWithTelemetryAllocatesNothing) {
  // The whole pipeline: Eq. 8 with the reversal boost and the adaptive law on the output
  // encoder (both), the wrench path and the impedance.
  const std::vector<std::string> overrides{
      "compensation.mode=both", "compensation.axis_sign=[1,1,-1]", "impedance.enabled=true",
      "hardware.plant.output_encoder.enabled=true", "hardware.plant.output_encoder.joints=true",
      // The default impedance with both compensations presses the experiment's stiff encoder
      // past the 15 N force limit within a second; this test is about allocation, not force.
      "safety.force_limit_N=200"};
  const LoadedConfig loaded = load_config(
      std::string(TELEOP_SOURCE_DIR) + "/config/experiments/tracking-5mm.yaml", overrides);
  check_pipeline(loaded);
  const Config& c = loaded.config;
  const core::KinematicModel model = model::load_urdf(c.robot.urdf);
  core::Controller controller(model, c.controller_params());
  const auto hardware = make_hardware(c, model);
  hardware->start();
  io::TelemetryLog log("");
  log.start();
  TickOptions options;
  options.period_s = 1.0 / c.loop.rate_hz;
  TeleopTick tick(controller, *hardware, &log, options);
  const auto master = make_master(loaded);
  tick.set_master(master.get());
  tick.hardware_ready();

  // Live gains arrive mid-run (built before the probe, as off the loop: building them may
  // allocate; published and applied under it); the
  // operator's clutch is pressed and released meanwhile. Applying them allocates nothing either.
  core::LiveGains gains = live_gains(c);
  gains.sequence = 1;
  gains.impedance.stiffness *= 0.5;
  gains.impedance_steps = core::impedance_steps(gains.impedance, options.period_s);
  gains.scale_position = 0.5;
  gains.wrench_cutoff_hz = 5.0;

  constexpr std::uint64_t kTicks = 5000;  // 5 s: through a sine peak and a reversal
  test::g_armed_allocations = 0;
  {
    const test::ScopedAllocationProbe probe;
    for (std::uint64_t k = 0; k < kTicks; ++k) {
      if (k == 2500) tick.request_retune(gains);
      tick.set_operator_clutch(k >= 3000 && k < 3200);
      tick.on_tick(k, static_cast<double>(k) * options.period_s);
    }
  }
  EXPECT_EQ(tick.gains_applied(), 1U);
  EXPECT_EQ(controller.params().impedance.stiffness[2], gains.impedance.stiffness[2]);
  log.stop_and_flush();
  EXPECT_EQ(test::g_armed_allocations.load(), 0U);
  EXPECT_EQ(tick.state(), State::kFollowing);
  EXPECT_EQ(log.samples_written() + log.samples_dropped(), kTicks);
}

}  // namespace
}  // namespace teleop::app
