#include <cstdio>
#include <string>

#include <teleop/app/report/boost_section.hpp>
#include <teleop/app/report/json_writer.hpp>

namespace teleop::app {

void BoostCount::add(std::uint8_t boosting, bool following) noexcept {
  if (!following) boosting = 0;  // a boost that outlives following is not the experiment's
  for (std::size_t j = 0; j < static_cast<std::size_t>(kJointCount); ++j) {
    const auto bit = static_cast<std::uint8_t>(1U << j);
    if ((boosting & bit) == 0U) continue;
    ++ticks_[j];
    if ((last_ & bit) == 0U) ++boosts_[j];
  }
  last_ = boosting;
}

SummarySection boost_section(const BoostCount& count) {
  JsonWriter w;
  w.begin_object();
  w.key("boosts").begin_array();
  for (const std::uint64_t n : count.boosts()) w.value(n);
  w.end_array();
  w.key("boosted_ticks").begin_array();
  for (const std::uint64_t n : count.ticks()) w.value(n);
  w.end_array();
  w.end_object();
  std::string text = "  reversal boost: boosts per motor";
  // Appended in two steps: `" " + std::to_string(n)` trips GCC 12's false -Wrestrict (PR 105329).
  for (const std::uint64_t n : count.boosts()) (text += ' ') += std::to_string(n);
  text += ", ticks on it";
  for (const std::uint64_t n : count.ticks()) (text += ' ') += std::to_string(n);
  return SummarySection{"reversal_boost", w.str(), text + "\n"};
}

}  // namespace teleop::app
