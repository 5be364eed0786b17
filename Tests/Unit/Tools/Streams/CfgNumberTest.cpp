/**
 * @file CfgNumberTest.cpp
 *
 * Numbers in .cfg files are finite decimal literals; offending tokens are echoed cut to a
 * readable length; ParameterRules reports a broken range at the attribute's line.
 */

#include "Unit/Tools/FrameworkTestSupport.h"
#include "Tools/Math/Angle.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/ParameterRules.h"
#include "Tools/Messages.h"
#include <gtest/gtest.h>

using FrameworkTest::contains;
using FrameworkTest::errorOf;
using FrameworkTest::readCfg;

STREAMABLE(TestCfgNumber,
{,
  (float)(0.f) x,
});

STREAMABLE(TestCfgAngle,
{,
  (Angle)(0_deg) a,
});

STREAMABLE(TestCfgRanged,
{,
  (int)(0) count,
  (float)(0.f) share,
  (std::string) name,
  (std::vector<TestCfgNumber>) points,
});

namespace
{
  std::string numberError(const std::string& token)
  {
    TestCfgNumber value;
    return errorOf<ConfigError>([&] { readCfg("x = " + token + ";", value); });
  }
}

TEST(CfgNumberTest, OnlyDecimalLiteralsAreNumbers)
{
  EXPECT_EQ(numberError("0x1p3"), "test.cfg:1: attribute 'x': '0x1p3' is not a number");
  EXPECT_EQ(numberError("0x10"), "test.cfg:1: attribute 'x': '0x10' is not a number");
  EXPECT_EQ(numberError("1e"), "test.cfg:1: attribute 'x': '1e' is not a number");
  TestCfgNumber value;
  for(const char* text : {"3", "-3.5", "+.5", "2.", "1e3", "-1.5E-2"})
    EXPECT_NO_THROW(readCfg(std::string("x = ") + text + ";", value)) << text;
  readCfg("x = 1.5e3;", value);
  EXPECT_EQ(value.x, 1500.f);
}

TEST(CfgNumberTest, NonFiniteNumbersAreErrors)
{
  for(const char* token : {"nan", "-nan", "inf", "-inf", "infinity", "1e999", "-1e39"})
    EXPECT_EQ(numberError(token), "test.cfg:1: attribute 'x': '" + std::string(token) + "' is not a finite number");
  TestCfgAngle angle;
  EXPECT_EQ(errorOf<ConfigError>([&] { readCfg("a = nan deg;", angle); }), "test.cfg:1: attribute 'a': 'nan deg' is not a finite number");
}

TEST(CfgNumberTest, LongTokensAreCut)
{
  const std::string key(10000000, 'k');
  TestCfgNumber value;
  const std::string error = errorOf<ConfigError>([&] { readCfg("x = 1;\n" + key + " = 2;", value); });
  EXPECT_EQ(error, "test.cfg:2: unknown attribute '" + std::string(80, 'k') + "\xe2\x80\xa6 (10000000 bytes)'");
  const std::string badValue = errorOf<ConfigError>([&] { readCfg("x = " + std::string(1000, '9') + "z;", value); });
  EXPECT_LT(badValue.size(), 200u);
  EXPECT_TRUE(contains(badValue, "(1001 bytes)' is not a number")) << badValue;
  // A UTF-8 character is not split.
  EXPECT_EQ(Messages::cut(std::string(79, 'a') + "\xc3\xa4" + "b"), std::string(79, 'a') + "\xe2\x80\xa6 (82 bytes)");
  EXPECT_EQ(Messages::cut("short"), "short");
}

TEST(CfgNumberTest, ParameterRulesNameTheLineAndTheValueAsWritten)
{
  InMapString stream("count = -5;\nshare = 1.5e0;\nname = bogus;\npoints = [\n  {x = 1;},\n  {x = -2;},\n];", "ranged.cfg");
  TestCfgRanged value;
  stream >> value;
  ParameterRules rules(stream);
  rules.atLeast("count", value.count, 1);
  rules.within("share", value.share, 0., 1.);
  rules.oneOf("name", value.name, {"tree", "forest"});
  for(std::size_t i = 0; i < value.points.size(); ++i)
    rules.nonNegative("points[" + std::to_string(i) + "].x", value.points[i].x);
  EXPECT_EQ(errorOf<ConfigError>([&] { rules.check(); }),
    "ranged.cfg:1: attribute 'count': -5 must be >= 1\n"
    "ranged.cfg:2: attribute 'share': 1.5e0 must be within [0, 1]\n"
    "ranged.cfg:3: attribute 'name': 'bogus' must be one of: tree, forest\n"
    "ranged.cfg:6: attribute 'points[1].x': -2 must be >= 0");
  ParameterRules good(stream);
  good.positive("points[0].x", value.points[0].x);
  EXPECT_NO_THROW(good.check());
}
