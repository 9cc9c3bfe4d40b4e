#include <atomic>
#include <cstdint>
#include <thread>

#include <gtest/gtest.h>

#include <teleop/core/spsc_ring.hpp>

namespace teleop::core {
namespace {

TEST(SpscRing, FifoOrderAndEmptyFull) {
  SpscRing<int, 4> ring;
  int out = -1;
  EXPECT_FALSE(ring.try_pop(out));
  EXPECT_EQ(out, -1);  // untouched when empty
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(ring.try_push(i));
  EXPECT_FALSE(ring.try_push(99));  // full: refused, nothing overwritten
  EXPECT_EQ(ring.size_approx(), 4U);
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(ring.try_pop(out));
    EXPECT_EQ(out, i);
  }
  EXPECT_FALSE(ring.try_pop(out));
  EXPECT_EQ(ring.size_approx(), 0U);
}

TEST(SpscRing, WrapsAroundManyTimes) {
  SpscRing<std::uint64_t, 8> ring;
  std::uint64_t next_in = 0;
  std::uint64_t next_out = 0;
  for (int round = 0; round < 1000; ++round) {
    for (int i = 0; i < 5; ++i) ASSERT_TRUE(ring.try_push(next_in++));
    std::uint64_t out = 0;
    for (int i = 0; i < 5; ++i) {
      ASSERT_TRUE(ring.try_pop(out));
      ASSERT_EQ(out, next_out++);
    }
  }
}

// Two threads, a bounded count: when the ring never refuses a push (the producer retries),
// the consumer sees every value exactly once and in order.
TEST(SpscRing, TwoThreadsDeliverInOrderWithoutLoss) {
  constexpr std::uint64_t kCount = 2'000'000;
  SpscRing<std::uint64_t, 1024> ring;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kCount; ++i) {
      while (!ring.try_push(i)) std::this_thread::yield();
    }
  });
  std::uint64_t expected = 0;
  std::uint64_t out = 0;
  bool in_order = true;
  while (expected < kCount) {
    if (ring.try_pop(out)) {
      in_order = in_order && out == expected;
      ++expected;
    } else {
      std::this_thread::yield();
    }
  }
  producer.join();
  EXPECT_TRUE(in_order);
  EXPECT_EQ(expected, kCount);
  EXPECT_FALSE(ring.try_pop(out));
}

// Two threads, producer never waits (like the loop): every value is either delivered (strictly
// increasing, so order holds and nothing is duplicated) or refused and counted; the two add up.
TEST(SpscRing, TwoThreadsFullRingDropsAreCounted) {
  constexpr std::uint64_t kCount = 500'000;
  constexpr std::uint64_t kConsumerParkedFor = 10'000;  // pushes before the consumer starts
  SpscRing<std::uint64_t, 64> ring;
  std::atomic<bool> consumer_may_start{false};
  std::atomic<bool> done{false};
  std::uint64_t dropped = 0;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kCount; ++i) {
      if (!ring.try_push(i)) ++dropped;
      if (i + 1 == kConsumerParkedFor) consumer_may_start.store(true, std::memory_order_release);
    }
    done.store(true, std::memory_order_release);
  });
  while (!consumer_may_start.load(std::memory_order_acquire)) std::this_thread::yield();
  std::uint64_t received = 0;
  std::uint64_t last = 0;
  bool increasing = true;
  std::uint64_t out = 0;
  std::uint64_t pops = 0;
  for (;;) {
    const bool finished = done.load(std::memory_order_acquire);
    while (ring.try_pop(out)) {
      increasing = increasing && (received == 0 || out > last);
      last = out;
      ++received;
      if (++pops % 256 == 0) std::this_thread::yield();  // a slow consumer: the ring fills
    }
    if (finished) break;
  }
  producer.join();
  EXPECT_TRUE(increasing);
  EXPECT_EQ(received + dropped, kCount);
  EXPECT_GE(received, 64U);  // at least what the ring held while the consumer was parked
  EXPECT_GE(dropped, kConsumerParkedFor - 64U);  // the parked phase overflowed for certain
}

TEST(SpscRing, SingleThreadDropsWhenFull) {
  SpscRing<int, 16> ring;
  int dropped = 0;
  for (int i = 0; i < 100; ++i) {
    if (!ring.try_push(i)) ++dropped;
  }
  EXPECT_EQ(dropped, 84);
  int out = 0;
  for (int i = 0; i < 16; ++i) {
    ASSERT_TRUE(ring.try_pop(out));
    EXPECT_EQ(out, i);  // the oldest values survive; the newest were refused
  }
}

}  // namespace
}  // namespace teleop::core
