/**
 * @file MatchCommandTest.cpp
 *
 * mcsda match (linked with the rendering library): --json of a match and of a series fits its
 * schema; usage errors and unknown scenarios.
 */

#include "Unit/Apps/Commands/JsonSchemaCheck.h"
#include "Unit/CommandTestSupport.h"
#include <gtest/gtest.h>

namespace
{
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";
}

TEST(MatchCommandTest, JsonOfAMatchAndOfASeries)
{
  std::string out, err;
  ASSERT_EQ(runCommand("match", {"--duration=6", "--config", config, "--json", "-"}, out, err), 0) << err;
  EXPECT_EQ(JsonSchemaCheck::check(out, "match"), "") << out;
  ASSERT_EQ(runCommand("match", {"--duration", "4", "--matches", "2", "--config", config, "--json", "-"}, out, err), 0) << err;
  EXPECT_EQ(JsonSchemaCheck::check(out, "match-series"), "") << out;
  EXPECT_EQ(nlohmann::json::parse(out)["matches"].size(), 2u);
}

TEST(MatchCommandTest, UsageErrorsAreOneLineNamingTheOption)
{
  std::string out, err;
  EXPECT_EQ(runCommand("match", {"--matches", "2", "--log", "x.log"}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda match: --log excludes --matches (see mcsda match --help)\n");
  EXPECT_EQ(runCommand("match", {"--size", "10x10"}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda match: --size: 10x10 is not WxH with each side even and in [16, 8192] (see mcsda match --help)\n");
  EXPECT_EQ(runCommand("render", {"x.log", "--size", "321x240", "--png", "6"}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda render: --size: 321x240 is not WxH with each side even and in [16, 8192] (see mcsda render --help)\n") << "one rule for videos and stills";
  EXPECT_EQ(runCommand("match", {"--opponent", "NoSuchStyle", "--config", config}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda match: no scenario 'NoSuchStyle' in " + config + "/Scenarios (there are: DeepDefense, Default, DirectAttack, HighPress, MCSDA, PassingAttack)\n");
}
