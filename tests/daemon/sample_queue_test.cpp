// SampleQueue's contract: bounded, FIFO, a full queue drops the new sample
// and counts it, the consumer sees the high-water mark; one producer thread
// and one consumer thread lose and reorder nothing.
#include "daemon/sample_queue.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace navd::daemon {
namespace {

TEST(SampleQueue, FullQueueDropsTheNewSampleAndCountsIt) {
  SampleQueue<int> q(3);
  EXPECT_TRUE(q.push(1));
  EXPECT_TRUE(q.push(2));
  EXPECT_TRUE(q.push(3));
  EXPECT_TRUE(q.full());
  EXPECT_FALSE(q.push(4));
  EXPECT_EQ(q.drops(), 1u);
  int out[8];
  ASSERT_EQ(q.pop(out, 8), 3u);
  EXPECT_EQ(out[0], 1);
  EXPECT_EQ(out[2], 3);
  EXPECT_EQ(q.high_water(), 3u);
  EXPECT_EQ(q.pop(out, 8), 0u);
  EXPECT_THROW(SampleQueue<int>(0), std::invalid_argument);
}

TEST(SampleQueue, OneProducerAndOneConsumerThreadLoseAndReorderNothing) {
  constexpr int kCount = 200000;
  SampleQueue<int> q(64);
  std::thread producer([&q] {
    for (int i = 0; i < kCount; ++i)
      while (!q.push(i)) std::this_thread::yield();
  });
  std::vector<int> got;
  got.reserve(kCount);
  int buf[32];
  while (static_cast<int>(got.size()) < kCount) {
    const std::size_t n = q.pop(buf, 32);
    got.insert(got.end(), buf, buf + n);
    if (n == 0) std::this_thread::yield();
  }
  producer.join();
  for (int i = 0; i < kCount; ++i) ASSERT_EQ(got[i], i);
  EXPECT_LE(q.high_water(), 64u);
}

}  // namespace
}  // namespace navd::daemon
