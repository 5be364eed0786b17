/**
 * @file SceneUnitsTest.cpp
 *
 * Tests of the value syntaxes: every unit suffix, booleans and colours.
 */

#include "Simulation/Scene/SceneUnits.h"
#include <gtest/gtest.h>

using Q = SceneUnits::Quantity;

namespace
{
  float value(const char* text, Q quantity)
  {
    const std::optional<float> result = SceneUnits::parse(text, quantity);
    EXPECT_TRUE(result.has_value()) << text;
    return result.value_or(-12345.f);
  }
}

TEST(SceneUnitsTest, Lengths)
{
  EXPECT_FLOAT_EQ(value("320mm", Q::length), 0.32f);
  EXPECT_FLOAT_EQ(value("5cm", Q::length), 0.05f);
  EXPECT_FLOAT_EQ(value("2dm", Q::length), 0.2f);
  EXPECT_FLOAT_EQ(value("1.5m", Q::length), 1.5f);
  EXPECT_FLOAT_EQ(value("0.5km", Q::length), 500.f);
  EXPECT_FLOAT_EQ(value("-3", Q::length), -3.f);
  EXPECT_FLOAT_EQ(value("7 mm", Q::length), 0.007f);
  EXPECT_FLOAT_EQ(value("+2", Q::length), 2.f);
  EXPECT_FALSE(SceneUnits::parse("5 furlong", Q::length));
  EXPECT_FALSE(SceneUnits::parse("5MM", Q::length));
  EXPECT_FALSE(SceneUnits::parse("mm", Q::length));
  EXPECT_FALSE(SceneUnits::parse("", Q::length));
  EXPECT_FALSE(SceneUnits::parse("1e999", Q::length));
}

TEST(SceneUnitsTest, AnglesAndAngularVelocities)
{
  EXPECT_FLOAT_EQ(value("90degree", Q::angle), 1.5707964f);
  EXPECT_FLOAT_EQ(value("2radian", Q::angle), 2.f);
  EXPECT_FLOAT_EQ(value("0.5", Q::angle), 0.5f);
  EXPECT_FALSE(SceneUnits::parse("90deg", Q::angle));
  EXPECT_FLOAT_EQ(value("180degree/s", Q::angularVelocity), 3.1415927f);
  EXPECT_FLOAT_EQ(value("3radian/s", Q::angularVelocity), 3.f);
  EXPECT_FALSE(SceneUnits::parse("3degree", Q::angularVelocity));
}

TEST(SceneUnitsTest, VelocitiesAccelerationsForces)
{
  EXPECT_FLOAT_EQ(value("100mm/s", Q::velocity), 0.1f);
  EXPECT_FLOAT_EQ(value("10cm/s", Q::velocity), 0.1f);
  EXPECT_FLOAT_EQ(value("1dm/s", Q::velocity), 0.1f);
  EXPECT_FLOAT_EQ(value("2m/s", Q::velocity), 2.f);
  EXPECT_FLOAT_EQ(value("0.001km/s", Q::velocity), 1.f);
  EXPECT_FLOAT_EQ(value("36km/h", Q::velocity), 10.f);
  EXPECT_FLOAT_EQ(value("-9810mm/s^2", Q::acceleration), -9.81f);
  EXPECT_FLOAT_EQ(value("-9.81m/s^2", Q::acceleration), -9.81f);
  EXPECT_FALSE(SceneUnits::parse("9.81m/s", Q::acceleration));
  EXPECT_FLOAT_EQ(value("4N", Q::force), 4.f);
  EXPECT_FALSE(SceneUnits::parse("4kN", Q::force));
}

TEST(SceneUnitsTest, MassesInertiasTimes)
{
  EXPECT_FLOAT_EQ(value("45g", Q::mass), 0.045f);
  EXPECT_FLOAT_EQ(value("1.2kg", Q::mass), 1.2f);
  EXPECT_FALSE(SceneUnits::parse("0", Q::mass));
  EXPECT_FALSE(SceneUnits::parse("-1kg", Q::mass));
  EXPECT_FLOAT_EQ(value("1000g*mm^2", Q::inertia), 1e-6f);
  EXPECT_FLOAT_EQ(value("0.25kg*m^2", Q::inertia), 0.25f);
  EXPECT_FLOAT_EQ(value("0.012s", Q::time), 0.012f);
  EXPECT_FALSE(SceneUnits::parse("0s", Q::time));
  EXPECT_FALSE(SceneUnits::parse("12ms", Q::time));
  EXPECT_FLOAT_EQ(value("3", Q::number), 3.f);
  EXPECT_FALSE(SceneUnits::parse("3m", Q::number));
}

TEST(SceneUnitsTest, VertexUnitScales)
{
  EXPECT_FLOAT_EQ(SceneUnits::lengthScale("mm").value(), 0.001f);
  EXPECT_FLOAT_EQ(SceneUnits::lengthScale("cm").value(), 0.01f);
  EXPECT_FLOAT_EQ(SceneUnits::lengthScale("dm").value(), 0.1f);
  EXPECT_FLOAT_EQ(SceneUnits::lengthScale("m").value(), 1.f);
  EXPECT_FLOAT_EQ(SceneUnits::lengthScale("km").value(), 1000.f);
  EXPECT_FALSE(SceneUnits::lengthScale("inch"));
  EXPECT_FALSE(SceneUnits::lengthScale(""));
}

TEST(SceneUnitsTest, Booleans)
{
  for(const char* text : {"true", "1", "on"})
    EXPECT_EQ(SceneUnits::parseBool(text), std::optional<bool>(true)) << text;
  for(const char* text : {"false", "0", "off"})
    EXPECT_EQ(SceneUnits::parseBool(text), std::optional<bool>(false)) << text;
  EXPECT_FALSE(SceneUnits::parseBool("yes"));
  EXPECT_FALSE(SceneUnits::parseBool("TRUE"));
}

TEST(SceneUnitsTest, HexColors)
{
  EXPECT_EQ(SceneUnits::parseColor("#f00"), std::optional<SceneColor>(SceneColor{1.f, 0.f, 0.f, 1.f}));
  EXPECT_EQ(SceneUnits::parseColor("#0f08"), std::optional<SceneColor>(SceneColor{0.f, 1.f, 0.f, 136.f / 255.f}));
  EXPECT_EQ(SceneUnits::parseColor("#0000ff"), std::optional<SceneColor>(SceneColor{0.f, 0.f, 1.f, 1.f}));
  EXPECT_EQ(SceneUnits::parseColor("#FF000080"), std::optional<SceneColor>(SceneColor{1.f, 0.f, 0.f, 128.f / 255.f}));
  EXPECT_FALSE(SceneUnits::parseColor("#ff00"
                                      "0"));
  EXPECT_FALSE(SceneUnits::parseColor("#ggg"));
  EXPECT_FALSE(SceneUnits::parseColor("red"));
}

TEST(SceneUnitsTest, RgbColors)
{
  const std::optional<SceneColor> percent = SceneUnits::parseColor("rgb(65%, 65%, 70%)");
  ASSERT_TRUE(percent);
  EXPECT_FLOAT_EQ(percent->r, 0.65f);
  EXPECT_FLOAT_EQ(percent->b, 0.7f);
  EXPECT_FLOAT_EQ(percent->a, 1.f);
  const std::optional<SceneColor> bytes = SceneUnits::parseColor("rgb(255,0,51)");
  ASSERT_TRUE(bytes);
  EXPECT_FLOAT_EQ(bytes->r, 1.f);
  EXPECT_FLOAT_EQ(bytes->b, 0.2f);
  const std::optional<SceneColor> alpha = SceneUnits::parseColor("rgba(0, 100%, 0, 0.25)");
  ASSERT_TRUE(alpha);
  EXPECT_FLOAT_EQ(alpha->g, 1.f);
  EXPECT_FLOAT_EQ(alpha->a, 0.25f);
  // rgba without alpha (as in B-Human's 2025 scenes) is opaque.
  const std::optional<SceneColor> noAlpha = SceneUnits::parseColor("rgba(40%, 40%, 40%)");
  ASSERT_TRUE(noAlpha);
  EXPECT_FLOAT_EQ(noAlpha->r, 0.4f);
  EXPECT_FLOAT_EQ(noAlpha->a, 1.f);
  EXPECT_FALSE(SceneUnits::parseColor("rgba(0, 0)"));
  EXPECT_FALSE(SceneUnits::parseColor("rgb(256, 0, 0)"));
  EXPECT_FALSE(SceneUnits::parseColor("rgb(0, 0)"));
  EXPECT_FALSE(SceneUnits::parseColor("rgb(0, 0, 0, 1)"));
  EXPECT_FALSE(SceneUnits::parseColor("rgba(0, 0, 0, 2)"));
  EXPECT_FALSE(SceneUnits::parseColor("rgb(0, 0, 101%)"));
  EXPECT_FALSE(SceneUnits::parseColor("rgb(0, 0, 0"));
}
