/**
 * @file BHMathTest.cpp
 *
 * Tests of the helpers in BHMath.h.
 */

#include "Tools/Math/BHMath.h"
#include <gtest/gtest.h>

static_assert(sgn(-4) == -1 && sgn(0) == 0 && sgn(7) == 1, "sgn is constexpr");
static_assert(bit(3) == 8u, "bit is constexpr");
static_assert(sqr(3) == 9, "sqr is constexpr");

namespace
{
  enum Flag
  {
    first,
    second,
    third
  };
}

TEST(BHMathTest, Sgn)
{
  EXPECT_EQ(sgn(-3), -1);
  EXPECT_EQ(sgn(0), 0);
  EXPECT_EQ(sgn(2.5f), 1);
  EXPECT_EQ(sgn(-0.1), -1);
  EXPECT_EQ(sgn(0u), 0);
  EXPECT_EQ(sgn(5u), 1);
  EXPECT_EQ(sgn(Angle(-1.f)), -1);
  EXPECT_EQ(sgn(Angle(1.f)), 1);
  EXPECT_EQ(sgn(Angle(0.f)), 0);
}

TEST(BHMathTest, SgnPosAndSgnNeg)
{
  EXPECT_EQ(sgnPos(0), 1);
  EXPECT_EQ(sgnPos(-2), -1);
  EXPECT_EQ(sgnPos(3.f), 1);
  EXPECT_EQ(sgnPos(0u), 1);
  EXPECT_EQ(sgnPos(Angle(-0.5f)), -1);
  EXPECT_EQ(sgnNeg(0), -1);
  EXPECT_EQ(sgnNeg(0.f), -1);
  EXPECT_EQ(sgnNeg(2), 1);
  EXPECT_EQ(sgnNeg(-2.f), -1);
}

TEST(BHMathTest, Sqr)
{
  EXPECT_EQ(sqr(-3), 9);
  EXPECT_FLOAT_EQ(sqr(1.5f), 2.25f);
}

TEST(BHMathTest, Bit)
{
  EXPECT_EQ(bit(0), 1u);
  EXPECT_EQ(bit(5), 32u);
  EXPECT_EQ(bit(31), 0x80000000u);
  EXPECT_EQ(bit(third), 4u);
  EXPECT_EQ(bit(first) | bit(second), 3u);
}

TEST(BHMathTest, BetweenIsInclusiveAndAcceptsEitherOrder)
{
  EXPECT_TRUE(between(5, 1, 10));
  EXPECT_TRUE(between(5, 10, 1));
  EXPECT_TRUE(between(1, 1, 10));
  EXPECT_TRUE(between(10, 1, 10));
  EXPECT_FALSE(between(11, 1, 10));
  EXPECT_FALSE(between(0, 10, 1));
  EXPECT_TRUE(between(0.5f, 0.f, 1.f));
}

TEST(BHMathTest, Clip)
{
  EXPECT_EQ(clip(5, 0, 10), 5);
  EXPECT_EQ(clip(-5, 0, 10), 0);
  EXPECT_EQ(clip(15, 0, 10), 10);
  EXPECT_FLOAT_EQ(clip(0.7f, 0.f, 0.5f), 0.5f);
}

TEST(BHMathTest, MapToRange)
{
  EXPECT_EQ(mapToRange(5, 0, 10, 0, 100), 50);
  EXPECT_EQ(mapToRange(-5, 0, 10, 0, 100), 0);
  EXPECT_EQ(mapToRange(20, 0, 10, 0, 100), 100);
  // Integer results are exact, not one less because of rounding.
  for(int i = 0; i <= 30; ++i)
    EXPECT_EQ(mapToRange(i, 0, 30, 0, 30), i);
  EXPECT_FLOAT_EQ(mapToRange(0.25f, 0.f, 1.f, 10.f, 20.f), 12.5f);
  EXPECT_FLOAT_EQ(mapToRange(2.f, 0.f, 4.f, 1.f, -1.f), 0.f);
  EXPECT_FLOAT_EQ(mapToRange(1000.f, 500.f, 1500.f, 0.f, 1.f), 0.5f);
}
