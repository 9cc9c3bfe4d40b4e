#include <array>
#include <atomic>
#include <cstdint>
#include <thread>

#include <gtest/gtest.h>

#include <teleop/core/latest_value.hpp>

namespace teleop::core {
namespace {

TEST(LatestValue, NothingPublishedReadsNothing) {
  LatestValue<int> box;
  int out = 7;
  EXPECT_FALSE(box.read(out));
  EXPECT_EQ(out, 7);
}

TEST(LatestValue, ReadTakesTheNewestOnce) {
  LatestValue<int> box;
  box.publish(1);
  box.publish(2);
  box.publish(3);
  int out = 0;
  EXPECT_TRUE(box.read(out));
  EXPECT_EQ(out, 3);
  EXPECT_FALSE(box.read(out));  // nothing newer
  EXPECT_EQ(out, 3);
  box.publish(4);
  EXPECT_TRUE(box.read(out));
  EXPECT_EQ(out, 4);
}

TEST(LatestValue, AlternatingPublishAndReadNeverLosesTheLatest) {
  LatestValue<std::uint64_t> box;
  std::uint64_t out = 0;
  for (std::uint64_t i = 1; i < 1000; ++i) {
    box.publish(i);
    if (i % 3 == 0) box.publish(i * 10);
    ASSERT_TRUE(box.read(out));
    ASSERT_EQ(out, i % 3 == 0 ? i * 10 : i);
  }
}

// A value whose parts must agree: a torn read would show mismatching words.
struct Stamped {
  std::array<std::uint64_t, 16> words{};
};

TEST(LatestValue, TwoThreadsNeverTearAndNeverGoBackwards) {
  constexpr std::uint64_t kCount = 300'000;
  LatestValue<Stamped> box;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    Stamped s;
    for (std::uint64_t i = 1; i <= kCount; ++i) {
      s.words.fill(i);
      box.publish(s);
    }
    done.store(true, std::memory_order_release);
  });
  bool consistent = true;
  bool monotonic = true;
  std::uint64_t last = 0;
  Stamped out;
  for (;;) {
    // Once done is seen, the last publish happened before this read: it cannot be missed.
    const bool finished = done.load(std::memory_order_acquire);
    if (box.read(out)) {
      for (const auto w : out.words) consistent = consistent && w == out.words[0];
      monotonic = monotonic && out.words[0] > last;
      last = out.words[0];
    }
    if (finished) break;
  }
  writer.join();
  EXPECT_TRUE(consistent);
  EXPECT_TRUE(monotonic);
  EXPECT_EQ(last, kCount);  // the final value is always delivered
}

}  // namespace
}  // namespace teleop::core
