#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <teleop/core/sequence_window.hpp>

namespace teleop::core {
namespace {

TEST(SequenceWindow, CountsGapsDuplicatesAndAReorderedNumberOnce) {
  SequenceWindow w;
  EXPECT_EQ(w.judge(100), SequenceOrder::kNewer);
  w.take(100);
  EXPECT_EQ(w.judge(99), SequenceOrder::kOld);  // before the stream's first: nothing known
  EXPECT_EQ(w.judge(100), SequenceOrder::kDuplicate);
  EXPECT_EQ(w.judge(102), SequenceOrder::kNewer);
  w.take(102);  // 101 skipped
  EXPECT_EQ(w.lost(), 1U);
  // issue 18: 101 arriving now was counted lost and replayed (or stale) both; now once.
  EXPECT_EQ(w.judge(101), SequenceOrder::kReordered);
  EXPECT_EQ(w.lost(), 0U);
  EXPECT_EQ(w.reordered(), 1U);
  EXPECT_EQ(w.judge(101), SequenceOrder::kDuplicate);  // and a second copy of it is a duplicate
  EXPECT_EQ(w.judge(102), SequenceOrder::kDuplicate);
  w.take(300);  // far ahead: 197 lost; the window is past 101
  EXPECT_EQ(w.lost(), 197U);
  EXPECT_EQ(w.judge(150), SequenceOrder::kOld);
  EXPECT_EQ(w.judge(290), SequenceOrder::kReordered);
  EXPECT_EQ(w.lost(), 196U);
}

// issue 18: a datagram refused downstream (stale) with a number 96 ahead moved the window, and
// the next 95 good ones were counted replayed. Marked instead of taken, it moves nothing.
TEST(SequenceWindow, AMarkedNumberIsNeitherLostNorInTheWay) {
  SequenceWindow w;
  w.take(10);
  w.mark(12);   // received, refused by the caller
  w.mark(106);  // beyond the window's ahead half: not remembered
  for (std::uint32_t s = 11; s < 106; ++s) {
    if (s == 12) continue;
    ASSERT_EQ(w.judge(s), SequenceOrder::kNewer) << s;
    w.take(s);
  }
  EXPECT_EQ(w.lost(), 0U);  // 12 was received
  EXPECT_EQ(w.reordered(), 0U);
  EXPECT_EQ(w.judge(106), SequenceOrder::kNewer);  // the good 106 is taken as ever
  // A long run refused downstream (a second of stale datagrams), then a good one: none lost.
  w.take(106);
  for (std::uint32_t s = 107; s < 400; ++s) w.mark(s);
  w.take(400);
  EXPECT_EQ(w.lost(), 0U);
}

TEST(SequenceWindow, WrapsAtTwoToThe32AndRestartsAFreshStream) {
  SequenceWindow w;
  w.take(0xFFFFFFFEU);
  EXPECT_EQ(w.judge(1), SequenceOrder::kNewer);
  w.take(1);  // 0xFFFFFFFF and 0 skipped
  EXPECT_EQ(w.lost(), 2U);
  EXPECT_EQ(w.judge(0xFFFFFFFFU), SequenceOrder::kReordered);
  w.restart();
  EXPECT_EQ(w.judge(5), SequenceOrder::kNewer);
  w.take(5);
  EXPECT_EQ(w.lost(), 1U);  // the counts stay; nothing before the new first is lost
}

// Property: a stream shuffled locally (pairs swapped within blocks of 11), some numbers dropped
// and some duplicated: every number sent is counted exactly once, as taken or as reordered, every
// copy again as a duplicate, and every number never sent as lost.
TEST(SequenceWindow, PropertyEveryNumberCountsOnceWhateverTheOrder) {
  std::mt19937 rng(18);
  for (int run = 0; run < 50; ++run) {
    std::vector<std::uint32_t> sent;
    const std::uint32_t start = static_cast<std::uint32_t>(rng());  // wraps in some runs
    std::uint32_t distinct = 0;
    std::uint32_t last = start;
    for (std::uint32_t i = 0; i < 2000; ++i) {
      if (i > 0 && rng() % 20 == 0) continue;  // dropped
      sent.push_back(start + i);
      ++distinct;
      last = start + i;
      if (rng() % 30 == 0) sent.push_back(start + i);  // duplicated
    }
    for (std::size_t i = 1; i + 10 < sent.size(); i += 11) {
      std::swap(sent[i], sent[i + rng() % 10]);
    }
    SequenceWindow w;
    std::uint64_t taken = 0;
    std::uint64_t duplicates = 0;
    for (const std::uint32_t s : sent) {
      switch (w.judge(s)) {
        case SequenceOrder::kNewer:
          w.take(s);
          ++taken;
          break;
        case SequenceOrder::kDuplicate:
        case SequenceOrder::kOld:
          ++duplicates;
          break;
        case SequenceOrder::kReordered:
          break;
      }
    }
    EXPECT_EQ(taken + w.reordered(), distinct) << run;
    EXPECT_EQ(duplicates, sent.size() - distinct) << run;
    EXPECT_EQ(w.lost(), (last - start + 1U) - distinct) << run;
  }
}

}  // namespace
}  // namespace teleop::core
