/**
 * @file RangeTest.cpp
 *
 * Tests of Range: empty ranges, containment, limiting, sizes, scaling, Allen relations and streaming.
 */

#include "Tools/Range.h"
#include "Unit/Tools/Math/MathTestStreams.h"
#include <gtest/gtest.h>
#include <limits>
#include <type_traits>

static_assert(std::is_base_of<Streamable, Rangef>::value, "Range is streamable");
static_assert(std::is_same<Rangea, Range<Angle>>::value && std::is_same<Rangei, Range<int>>::value && std::is_same<Rangeuc, Range<unsigned char>>::value, "aliases");

TEST(RangeTest, DefaultRangeIsEmpty)
{
  const Rangef r;
  EXPECT_EQ(r.min, std::numeric_limits<float>::max());
  EXPECT_EQ(r.max, std::numeric_limits<float>::lowest());
  EXPECT_FALSE(r.isInside(0.f));
  EXPECT_FALSE(r.isInside(1e30f));
  EXPECT_FALSE(Rangei().isInside(0));
  EXPECT_FALSE(Rangea().isInside(0.f));
  EXPECT_FALSE(Rangeuc().isInside(100));
  // An empty range has min > max, so isInside treats it as circular: only the extreme values are inside.
  EXPECT_TRUE(Rangeuc().isInside(0));
  EXPECT_TRUE(r.isInside(std::numeric_limits<float>::max()));
}

TEST(RangeTest, AddGrowsTheRange)
{
  Rangef r;
  r.add(3.f);
  EXPECT_EQ(r, Rangef(3.f, 3.f));
  r.add(-1.f).add(2.f);
  EXPECT_EQ(r, Rangef(-1.f, 3.f));
  r.add(Rangef(0.f, 10.f));
  EXPECT_EQ(r, Rangef(-1.f, 10.f));
  Rangei i;
  i.add(Rangei(4, 5));
  EXPECT_EQ(i, Rangei(4, 5));
}

TEST(RangeTest, SingleValueRange)
{
  const Rangei r(5);
  EXPECT_EQ(r.min, 5);
  EXPECT_EQ(r.max, 5);
  EXPECT_EQ(r.getSize(), 0);
  EXPECT_TRUE(r.isInside(5));
  EXPECT_FALSE(r.isInside(6));
}

TEST(RangeTest, IsInsideIsInclusiveAndHandlesCircularRanges)
{
  const Rangef r(-1.f, 2.f);
  EXPECT_TRUE(r.isInside(-1.f));
  EXPECT_TRUE(r.isInside(2.f));
  EXPECT_TRUE(r.isInside(0.f));
  EXPECT_FALSE(r.isInside(2.001f));
  EXPECT_FALSE(r.isInside(-1.001f));

  // Circular: everything outside (-170deg, 170deg).
  const Rangea behind(170_deg, -170_deg);
  EXPECT_TRUE(behind.isInside(pi));
  EXPECT_TRUE(behind.isInside(-175_deg));
  EXPECT_FALSE(behind.isInside(0.f));
}

TEST(RangeTest, LimitClampAndClamped)
{
  const Rangef r(0.f, 10.f);
  EXPECT_EQ(r.limit(-5.f), 0.f);
  EXPECT_EQ(r.limit(15.f), 10.f);
  EXPECT_EQ(r.limit(5.f), 5.f);
  EXPECT_EQ(r.clamped(11.f), 10.f);
  float v = -3.f;
  float& result = r.clamp(v);
  EXPECT_EQ(&result, &v);
  EXPECT_EQ(v, 0.f);
  EXPECT_EQ(r.limit(Rangef(-5.f, 5.f)), Rangef(0.f, 5.f));
  EXPECT_EQ(Rangei(1, 3).limit(7), 3);
  EXPECT_EQ(Rangea(-pi_2, pi_2).limit(pi), pi_2);
}

TEST(RangeTest, ClampEigenObjects)
{
  const Rangef r(-1.f, 1.f);
  Vector3f v(-2.f, 0.5f, 3.f);
  r.clamp(v);
  EXPECT_EQ(v, Vector3f(-1.f, 0.5f, 1.f));
  const Vector2f w(5.f, -5.f);
  EXPECT_EQ(r.clamped(w), Vector2f(1.f, -1.f));
  EXPECT_EQ(w, Vector2f(5.f, -5.f));
}

TEST(RangeTest, SizeCenterAndScale)
{
  const Rangef r(2.f, 6.f);
  EXPECT_EQ(r.getSize(), 4.f);
  EXPECT_EQ(r.getCenter(), 4.f);
  EXPECT_EQ(Rangei(1, 4).getCenter(), 2);
  EXPECT_EQ(Rangeuc(10, 250).getSize(), 240);
  EXPECT_FLOAT_EQ(r.scale(0.5f, Rangef(0.f, 1.f)), 4.f);
  EXPECT_FLOAT_EQ(r.scale(2.f, Rangef(0.f, 1.f)), 6.f);
  EXPECT_FLOAT_EQ(Rangef::ZeroOneRange().scale(-1.f, Rangef::OneRange()), 0.f);
  EXPECT_EQ(Rangef::ZeroOneRange(), Rangef(0.f, 1.f));
  EXPECT_EQ(Rangef::OneRange(), Rangef(-1.f, 1.f));
}

TEST(RangeTest, ComparisonsAndRelations)
{
  const Rangef a(0.f, 2.f);
  EXPECT_TRUE(a == Rangef(0.f, 2.f));
  EXPECT_TRUE(a != Rangef(0.f, 3.f));
  EXPECT_TRUE(a < Rangef(3.f, 4.f));
  EXPECT_TRUE(Rangef(3.f, 4.f) > a);
  EXPECT_TRUE(a.meets(Rangef(2.f, 3.f)));
  EXPECT_TRUE(a.overlaps(Rangef(1.f, 3.f)));
  EXPECT_TRUE(a.during(Rangef(-1.f, 3.f)));
  EXPECT_TRUE(Rangef(-1.f, 3.f).contains(a));
  EXPECT_FLOAT_EQ(a.intersectionSizeWith(Rangef(1.f, 5.f)), 1.f);
  EXPECT_FLOAT_EQ(a.intersectionSizeWith(Rangef(3.f, 5.f)), 0.f);
}

TEST(RangeTest, StreamsMinAndMax)
{
  Rangef r(-1.5f, 2.f);
  MathTest::RecordingOut out;
  out << r;
  EXPECT_EQ(out.text.str(), "{min=-1.5;max=2;}");

  Rangea a(-1.f, 1.f);
  MathTest::RecordingOut angleOut;
  angleOut << a;
  EXPECT_EQ(angleOut.text.str(), "{min=a-1;max=a1;}");

  MathTest::MapIn in;
  in.values = {{"min", 3.0}, {"max", 7.0}};
  Rangei i;
  in >> i;
  EXPECT_EQ(i, Rangei(3, 7));
}
