/**
 * @file ReusingQueueTest.cpp
 *
 * The queue over reused slots: first in, first out like std::deque through growth and wrap-around,
 * and a slot handed out again still holds what was last in it (its memory kept).
 */

#include "Simulation/World/ReusingQueue.h"
#include <deque>
#include <gtest/gtest.h>
#include <random>
#include <vector>

TEST(ReusingQueueTest, ItIsFirstInFirstOutLikeADeque)
{
  ReusingQueue<int> queue;
  std::deque<int> expected;
  std::mt19937 random(5);
  int next = 0;
  for(int round = 0; round < 2000; ++round)
  {
    // Phases of growth and of shrinking, so that the ring grows while it wraps around.
    const bool push = expected.empty() || std::uniform_int_distribution<int>(0, 9)(random) < ((round / 200) % 2 ? 3 : 7);
    if(push)
    {
      queue.pushBack() = next;
      expected.push_back(next++);
    }
    else
    {
      ASSERT_EQ(queue.front(), expected.front());
      queue.popFront();
      expected.pop_front();
    }
    ASSERT_EQ(queue.size(), expected.size());
    ASSERT_EQ(queue.empty(), expected.empty());
    for(std::size_t i = 0; i < expected.size(); ++i)
      ASSERT_EQ(queue[i], expected[i]) << "entry " << i << " in round " << round;
  }
}

TEST(ReusingQueueTest, ASlotIsHandedOutAgainWithItsContents)
{
  ReusingQueue<std::vector<int>> queue;
  queue.pushBack().assign(100, 1);
  queue.pushBack().assign(50, 2);
  const int* memory = queue.front().data();
  queue.popFront();
  queue.popFront();
  // Two slots, both free: the next entry is the first slot again, its vector as it was.
  std::vector<int>& reused = queue.pushBack();
  EXPECT_EQ(reused.size(), 100u);
  EXPECT_EQ(reused.data(), memory);
  reused.assign(80, 3); // within its capacity: no new memory
  EXPECT_EQ(reused.data(), memory);
  EXPECT_EQ(queue.size(), 1u);
}
