// Core's fault list is the one description of the faults: every enum value has its row (in enum
// order, so the count is the list's), every name is distinct, and the telemetry's
// controller_status codes stay the ones the logs already hold, one code for one meaning.

#include <set>
#include <string>

#include <gtest/gtest.h>

#include <teleop/core/controller_status.hpp>
#include <teleop/core/fault.hpp>

namespace teleop::core {
namespace {

// Every enumerator the list makes, as the enum has them.
constexpr std::array kEveryFault{
#define TELEOP_FAULT_VALUE(id, ...) Fault::id,
    TELEOP_FAULT_LIST(TELEOP_FAULT_VALUE)
#undef TELEOP_FAULT_VALUE
};

TEST(FaultList, EveryFaultHasOneRowInEnumOrder) {
  ASSERT_EQ(kEveryFault.size(), kFaultCount);
  std::set<std::string> names;
  for (std::size_t i = 0; i < kFaultCount; ++i) {
    EXPECT_EQ(static_cast<std::size_t>(kEveryFault[i]), i) << "the enum counts from 0, gapless";
    const FaultInfo& f = kFaultTable[i];
    EXPECT_EQ(f.fault, kEveryFault[i]);
    EXPECT_EQ(&info(kEveryFault[i]), &f);
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_STREQ(to_string(f.fault), f.name);
    EXPECT_NE(std::string(f.raised_when), "") << f.name;
    EXPECT_NE(std::string(f.daemon_does), "") << f.name;
    EXPECT_NE(std::string(f.operator_does), "") << f.name;
  }
  EXPECT_STREQ(to_string(static_cast<Fault>(kFaultCount)), "unknown");
}

// The CSV's controller_status values from before the list (ok 0 ... jogged 15): a log written
// by either version reads the same. A new progress value or controller fault takes a new code.
TEST(FaultList, TheTelemetryCodesAreTheLogsAndDistinct) {
  const std::pair<ControllerStatus, int> kLogged[] = {
      {Progress::kOk, 0},
      {Progress::kHolding, 1},
      {Fault::kIkFailed, 2},
      {Fault::kStepTooLarge, 3},
      {Fault::kInvalidInput, 4},
      {Progress::kHoming, 5},
      {Progress::kHomed, 6},
      {Progress::kNoGoal, 7},
      {Progress::kMasterStale, 8},
      {Fault::kForceLimit, 9},
      {Fault::kOscillation, 10},
      {Fault::kJointPositionLimit, 11},
      {Fault::kJointVelocityLimit, 12},
      {Fault::kInvalidGoal, 13},
      {Progress::kJogging, 14},
      {Progress::kJogged, 15},
      {Fault::kInvalidImpedance, 17},  // new since: an unused code
  };
  for (const auto& [status, code] : kLogged) EXPECT_EQ(status.code(), code) << to_string(status);

  std::set<int> codes;
  for (int p = 0; p < static_cast<int>(Progress::kRefused); ++p) {
    const auto progress = static_cast<Progress>(p);
    if (std::string(to_string(progress)) == "unknown") continue;  // a gap: a fault's code
    EXPECT_TRUE(codes.insert(ControllerStatus(progress).code()).second) << to_string(progress);
  }
  for (const Fault f : kEveryFault) {
    if (info(f).status_code == kNoStatusCode) continue;  // latched by the tick, not a step
    EXPECT_TRUE(codes.insert(ControllerStatus(f).code()).second) << to_string(f);
  }
  EXPECT_EQ(codes.size(), std::size(kLogged));
}

TEST(ControllerStatus, IsProgressOrARefusingFault) {
  const ControllerStatus ok = Progress::kOk;
  EXPECT_EQ(ok.progress(), Progress::kOk);
  EXPECT_FALSE(ok.fault().has_value());
  EXPECT_STREQ(to_string(ControllerStatus(Progress::kMasterStale)), "master_stale");

  const ControllerStatus refused = Fault::kForceLimit;
  EXPECT_EQ(refused.progress(), Progress::kRefused);
  EXPECT_EQ(refused.fault(), Fault::kForceLimit);
  EXPECT_STREQ(to_string(refused), "force_limit");
  EXPECT_NE(refused, ControllerStatus(Fault::kOscillation));
  EXPECT_NE(refused, ok);
}

}  // namespace
}  // namespace teleop::core
