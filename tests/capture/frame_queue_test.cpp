#include "capture/frame_queue.h"

#include <gtest/gtest.h>

#include <thread>

namespace pairlab::capture {
namespace {

using namespace std::chrono_literals;

TEST(FrameQueue, FullQueueDropsTheOldestAndCountsIt) {
  FrameQueue<int> queue(3);
  EXPECT_TRUE(queue.push(1));
  EXPECT_TRUE(queue.push(2));
  EXPECT_TRUE(queue.push(3));
  EXPECT_FALSE(queue.push(4));
  EXPECT_EQ(queue.dropped(), 1);
  EXPECT_EQ(queue.pop_batch(10, 0ms), (std::vector<int>{2, 3, 4}));
}

TEST(FrameQueue, PopTakesAtMostTheBatchSize) {
  FrameQueue<int> queue(10);
  for (int i = 0; i < 5; ++i) queue.push(i);
  EXPECT_EQ(queue.pop_batch(2, 0ms), (std::vector<int>{0, 1}));
  EXPECT_EQ(queue.size(), 3u);
}

TEST(FrameQueue, PopWaitsForAProducerOnAnotherThread) {
  FrameQueue<int> queue(4);
  std::thread producer([&] {
    std::this_thread::sleep_for(20ms);
    queue.push(42);
  });
  auto batch = queue.pop_batch(4, 5000ms);
  producer.join();
  EXPECT_EQ(batch, std::vector<int>{42});
}

TEST(FrameQueue, CloseWakesTheConsumerAndRefusesLaterFrames) {
  FrameQueue<int> queue(4);
  queue.push(1);
  queue.close();
  EXPECT_FALSE(queue.push(2));
  EXPECT_EQ(queue.dropped(), 1);
  EXPECT_EQ(queue.pop_batch(4, 5000ms), std::vector<int>{1});
  EXPECT_TRUE(queue.closed_and_empty());
  EXPECT_TRUE(queue.pop_batch(4, 5000ms).empty());  // returns at once once closed
}

}  // namespace
}  // namespace pairlab::capture
