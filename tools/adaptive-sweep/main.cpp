// adaptive-sweep: where the sampled adaptive backlash law holds on the plant's joint model. Runs
// the single-joint bench (a TendonSheathJoint behind a servo, the cable-conduit paper's mixed
// master motion) with and without the law over the gain k, the switching term's slope Dmax/ε
// and the motor lag, and prints a Markdown table of the peak-to-peak error reduction.
//   adaptive-sweep [--velocity RAD_S] [--acceleration RAD_S2]
// The other parameters are the paper's (α = 5, δ1 = δ2 = 10) and the bench's (b = 0.2 rad).

#include <array>
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include <teleop/hw/sim/single_joint_bench.hpp>

namespace {

constexpr double kSwitchingWidth_rad = 0.05;  // ε; Dmax = (Dmax/ε)·ε
constexpr double kScoreFrom_s = 10.0;         // past the start-up
constexpr double kScoreTo_s = 30.0;           // one period of the mixed motion (20 s)

}  // namespace

int main(int argc, char** argv) {
  teleop::hw::sim::JointLoopParams base = teleop::hw::sim::conduit_bench();
  CLI::App cli{
      "adaptive-sweep: the adaptive backlash law's stability region on the plant's joint model.\n"
      "Runs the cable-conduit paper's single-joint bench with and without the law over the gain "
      "k,\n"
      "the switching slope Dmax/eps and the motor lag, and prints a Markdown table of the\n"
      "peak-to-peak error reduction (below 1: the law makes it worse). Takes a minute or two."};
  cli.add_option("--velocity", base.servo.max_velocity_rad_s, "the motor's top speed [rad/s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cli.add_option("--acceleration", base.servo.max_acceleration_rad_s2,
                 "the motor's acceleration limit [rad/s^2]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(cli, argc, argv);
  base.duration_s = kScoreTo_s;
  const std::array<double, 6> gains{2.0, 5.0, 10.0, 15.0, 20.0, 30.0};
  const std::array<double, 4> slopes{0.0, 2.0, 5.0, 10.0};
  const std::array<double, 4> lags{0.005, 0.01, 0.02, 0.04};
  std::printf(
      "p2p error without / with the law over %g–%g s (× lower; about 2× or less: a limit "
      "cycle across the backlash at 10–20 Hz)\n",
      kScoreFrom_s, kScoreTo_s);
  std::printf("motor: %.3g rad/s, %.4g rad/s²; ε = %g rad\n\n", base.servo.max_velocity_rad_s,
              base.servo.max_acceleration_rad_s2, kSwitchingWidth_rad);
  std::printf("| lag | Dmax/ε |");
  for (const double k : gains) std::printf(" k = %g |", k);
  std::printf("\n|---|---|");
  for (std::size_t i = 0; i < gains.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (const double lag : lags) {
    teleop::hw::sim::JointLoopParams off = base;
    off.servo.time_constant_s = lag;
    off.adaptive = false;
    const double p2p_off = teleop::hw::sim::run_joint_loop(off).p2p_rad(kScoreFrom_s, kScoreTo_s);
    for (const double slope : slopes) {
      std::printf("| %g ms | %g |", lag * 1e3, slope);
      for (const double k : gains) {
        teleop::hw::sim::JointLoopParams on = off;
        on.adaptive = true;
        on.law.k = k;
        on.law.switching_width_rad = kSwitchingWidth_rad;
        on.law.disturbance_max_rad = slope * kSwitchingWidth_rad;
        const auto r = teleop::hw::sim::run_joint_loop(on);
        if (!r.finite) {
          std::printf(" diverged |");
          continue;
        }
        std::printf(" %.1f× |", p2p_off / r.p2p_rad(kScoreFrom_s, kScoreTo_s));
      }
      std::printf("\n");
    }
  }
  return 0;
}
