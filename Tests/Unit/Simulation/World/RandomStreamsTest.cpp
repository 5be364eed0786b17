/**
 * @file RandomStreamsTest.cpp
 *
 * Tests of the table of random streams: no two streams share a number, every stream is listed
 * once with what it drives, and the seeds of different streams, members and indices differ.
 */

#include "Simulation/World/RandomStreams.h"
#include <gtest/gtest.h>
#include <set>
#include <stdexcept>
#include <string>

TEST(RandomStreamsTest, NoTwoStreamsShareANumber)
{
  std::set<std::uint64_t> numbers;
  std::set<std::string> names;
  for(const RandomStreamInfo& info : RandomStreams::all())
  {
    EXPECT_GE(info.count, 1u) << info.name;
    EXPECT_TRUE(names.insert(info.name).second) << info.name << " listed twice";
    for(std::uint64_t n = 0; n < info.count; ++n)
      EXPECT_TRUE(numbers.insert(static_cast<std::uint64_t>(info.stream) + n).second) << info.name << " shares the number " << static_cast<std::uint64_t>(info.stream) + n;
    EXPECT_FALSE(std::string(info.drives).empty()) << info.name;
  }
}

TEST(RandomStreamsTest, DifferentStreamsMembersAndIndicesGiveDifferentSeeds)
{
  std::set<std::uint64_t> seeds;
  for(const RandomStreamInfo& info : RandomStreams::all())
  {
    EXPECT_TRUE(seeds.insert(streamSeed(42, info.stream)).second) << info.name;
    EXPECT_TRUE(seeds.insert(streamSeed(42, info.stream, {0})).second) << info.name;
    EXPECT_TRUE(seeds.insert(streamSeed(42, info.stream, {1, 0})).second) << info.name;
    EXPECT_TRUE(seeds.insert(streamSeed(42, info.stream, {0, 1})).second) << info.name << ": the order of the indices counts";
    EXPECT_TRUE(seeds.insert(streamSeed(43, info.stream)).second) << info.name;
  }
  EXPECT_NE(memberSeed(7, RandomStream::robotPerception, 0), memberSeed(7, RandomStream::robotPerception, 1));
  EXPECT_EQ(streamSeed(9, RandomStream::rollouts, {3, 4}), streamSeed(9, RandomStream::rollouts, {3, 4})) << "a function of its inputs";
  EXPECT_THROW(memberSeed(7, RandomStream::teamCommunication, 1), std::out_of_range) << "a stream of one number has one member";
}
