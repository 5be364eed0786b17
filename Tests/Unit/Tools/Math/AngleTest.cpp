/**
 * @file AngleTest.cpp
 *
 * Tests of Angle, its literals and normalisation, and Constants.h.
 */

#include "Tools/Math/Angle.h"
#include <gtest/gtest.h>
#include <cmath>
#include <limits>

constexpr Angle halfTurn = 180_deg;
constexpr Angle quarterTurn = 90_deg;
static_assert(halfTurn == pi, "180_deg is exactly pi");
static_assert(quarterTurn == pi_2, "90_deg is exactly pi/2");
static_assert(Angle::fromDegrees(45).toDegrees() == 45.f, "degree round trip");

namespace
{
  bool inNormalRange(float a)
  {
    return a >= -pi && a < pi;
  }
}

TEST(AngleTest, ConstantsHaveTheirValues)
{
  EXPECT_FLOAT_EQ(pi, 3.14159265f);
  EXPECT_FLOAT_EQ(pi2, 2.f * pi);
  EXPECT_FLOAT_EQ(pi3_2, 1.5f * pi);
  EXPECT_FLOAT_EQ(pi_2, pi / 2.f);
  EXPECT_FLOAT_EQ(pi_4, pi / 4.f);
  EXPECT_FLOAT_EQ(pi_8, pi / 8.f);
  EXPECT_FLOAT_EQ(pi3_4, 0.75f * pi);
  EXPECT_FLOAT_EQ(Constants::e, std::exp(1.f));
  EXPECT_FLOAT_EQ(Constants::g, 9806.65f);
}

TEST(AngleTest, DefaultsToZeroAndConvertsBothWays)
{
  const Angle zero;
  EXPECT_EQ(static_cast<float>(zero), 0.f);

  Angle a = 1.5f;
  const float f = a;
  EXPECT_EQ(f, 1.5f);

  a += 0.5f;
  EXPECT_EQ(a, 2.f);
  a -= 1.f;
  EXPECT_EQ(a, 1.f);
  a *= 3.f;
  EXPECT_EQ(a, 3.f);
  a /= 2.f;
  EXPECT_EQ(a, 1.5f);
  EXPECT_EQ(-a, -1.5f);

  // The non-const conversion yields an lvalue.
  static_cast<float&>(a) = 0.25f;
  EXPECT_EQ(a, 0.25f);
  EXPECT_TRUE(std::isfinite(a));
  EXPECT_EQ(std::abs(Angle(-2.f)), 2.f);
}

TEST(AngleTest, Literals)
{
  EXPECT_EQ(180_deg, pi);
  EXPECT_EQ(-90_deg, -pi_2);
  EXPECT_FLOAT_EQ(45.5_deg, 45.5f * pi / 180.f);
  EXPECT_EQ(1_rad, 1.f);
  EXPECT_EQ(1.5_rad, 1.5f);
  EXPECT_EQ(0_deg, 0.f);
}

TEST(AngleTest, DegreeConversions)
{
  EXPECT_EQ(Angle::fromDegrees(90), pi_2);
  EXPECT_EQ(Angle::fromDegrees(90.f), pi_2);
  EXPECT_FLOAT_EQ(Angle::fromDegrees(-30.f), -pi / 6.f);
  EXPECT_EQ(Angle(pi).toDegrees(), 180.f);
  EXPECT_FLOAT_EQ(Angle(-pi_4).toDegrees(), -45.f);
  EXPECT_FLOAT_EQ(toDegrees(pi_2), 90.f);
  EXPECT_DOUBLE_EQ(toDegrees(1.0), static_cast<double>(180.f / pi));
  EXPECT_FLOAT_EQ(toDegrees(Angle(pi)), 180.f);
}

TEST(AngleTest, NormalizeKeepsValuesInsideTheRange)
{
  EXPECT_EQ(Angle::normalize(0.f), 0.f);
  EXPECT_EQ(Angle::normalize(1.f), 1.f);
  EXPECT_EQ(Angle::normalize(-pi), -pi);
  const float belowPi = std::nextafter(pi, 0.f);
  EXPECT_EQ(Angle::normalize(belowPi), belowPi);
}

TEST(AngleTest, NormalizeMapsPiToMinusPi)
{
  EXPECT_EQ(Angle::normalize(pi), -pi);
  Angle a = pi;
  EXPECT_EQ(a.normalize(), -pi);
}

TEST(AngleTest, NormalizeWrapsMultiplesOfTwoPi)
{
  EXPECT_NEAR(Angle::normalize(pi2), 0.f, 1e-6f);
  EXPECT_NEAR(Angle::normalize(-pi2), 0.f, 1e-6f);
  // 3 * pi rounded to float may end up on either side of the boundary.
  EXPECT_NEAR(std::abs(Angle::normalize(3.f * pi)), pi, 1e-5f);
  EXPECT_NEAR(std::abs(Angle::normalize(-3.f * pi)), pi, 1e-5f);
  EXPECT_NEAR(Angle::normalize(3.0 * static_cast<double>(pi)), -static_cast<double>(pi), 1e-6);
  EXPECT_NEAR(Angle::normalize(7.5f * pi), -pi_2, 1e-5f);
  EXPECT_NEAR(Angle::normalize(-7.5f * pi), pi_2, 1e-5f);
  EXPECT_NEAR(Angle::normalize(270_deg), -pi_2, 1e-6f);
  EXPECT_NEAR(Angle::normalize(-270_deg), pi_2, 1e-6f);
  EXPECT_NEAR(Angle::normalize(1.f + 100.f * pi2), 1.f, 1e-3f);
  EXPECT_NEAR(Angle::normalize(-1.f - 100.f * pi2), -1.f, 1e-3f);
}

TEST(AngleTest, NormalizeHandlesHugeValues)
{
  // Far beyond the range of int, where truncating the number of turns would overflow.
  for(const float v : {1e10f, -1e10f, 3e20f, -3e20f, std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest()})
    EXPECT_TRUE(inNormalRange(Angle::normalize(v))) << v;
}

TEST(AngleTest, NormalizeResultIsAlwaysInRange)
{
  for(float v = -50.f; v <= 50.f; v += 0.01f)
    ASSERT_TRUE(inNormalRange(Angle::normalize(v))) << v;
  // Values next to the boundaries of each turn, where rounding could land on pi.
  for(int k = -20; k <= 20; ++k)
    for(const float v : {std::nextafter(-pi + static_cast<float>(k) * pi2, -1e9f), std::nextafter(pi + static_cast<float>(k) * pi2, 1e9f),
          -pi + static_cast<float>(k) * pi2, pi + static_cast<float>(k) * pi2})
      ASSERT_TRUE(inNormalRange(Angle::normalize(v))) << v;
  EXPECT_TRUE(inNormalRange(Angle::normalize(std::nextafter(-pi, -4.f))));
}

TEST(AngleTest, NormalizeWorksForDoubleAndAngle)
{
  const double d = Angle::normalize(3.0 * static_cast<double>(pi2) + 0.5);
  EXPECT_NEAR(d, 0.5, 1e-5);
  const Angle a = Angle::normalize(Angle(-pi3_2));
  EXPECT_NEAR(a, pi_2, 1e-6f);
}

TEST(AngleTest, MemberNormalizeIsInPlaceAndChainable)
{
  Angle a = 450_deg;
  Angle& result = a.normalize();
  EXPECT_EQ(&result, &a);
  EXPECT_NEAR(a, pi_2, 1e-6f);
}

TEST(AngleTest, DiffAbsTakesTheShortWayRound)
{
  EXPECT_NEAR(Angle(170_deg).diffAbs(-170_deg), 20_deg, 1e-5f);
  EXPECT_NEAR(Angle(-170_deg).diffAbs(170_deg), 20_deg, 1e-5f);
  EXPECT_NEAR(Angle(10_deg).diffAbs(30_deg), 20_deg, 1e-6f);
  EXPECT_NEAR(Angle(0.f).diffAbs(pi), pi, 1e-6f);
  EXPECT_EQ(Angle(1.f).diffAbs(1.f), 0.f);
}

TEST(AngleTest, NumericLimitsAreThoseOfFloat)
{
  EXPECT_EQ(std::numeric_limits<Angle>::max(), std::numeric_limits<float>::max());
  EXPECT_EQ(std::numeric_limits<Angle>::lowest(), std::numeric_limits<float>::lowest());
  EXPECT_TRUE(std::numeric_limits<Angle>::is_specialized);
}
