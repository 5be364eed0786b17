/**
 * @file EvaluateCommandTest.cpp
 *
 * mcsda evaluate does not over-claim: from one match it gives no interval and no verdict (n/a in
 * the text, null in the JSON).
 */

#include "Unit/CommandTestSupport.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace
{
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";
  const std::string policy = config + "/Policies/mcsdaDefender.cfg";
}

TEST(EvaluateCommandTest, OneMatchGivesNoIntervalAndNoVerdict)
{
  std::string out, err;
  ASSERT_EQ(runCommand("evaluate", {policy, "--baseline", policy, "--matches", "1", "--duration", "6", "--config", config, "--quiet"}, out, err), 0) << err;
  EXPECT_NE(out.find("n/a (1 match)"), std::string::npos) << out;
  EXPECT_NE(out.find(policy + ": no verdict from 1 match (a confidence interval needs 2 or more)"), std::string::npos) << out;
  EXPECT_EQ(out.find("the reward is"), std::string::npos) << out;

  ASSERT_EQ(runCommand("evaluate", {policy, "--baseline", policy, "--matches", "1", "--duration", "6", "--config", config, "--quiet", "--json", "-"}, out, err), 0) << err;
  const nlohmann::json json = nlohmann::json::parse(out);
  for(const nlohmann::json& row : json["policies"])
  {
    EXPECT_TRUE(row["reward"]["low"].is_null()) << row;
    EXPECT_TRUE(row["reward"]["high"].is_null()) << row;
  }
  EXPECT_TRUE(json["policies"][1]["difference"]["low"].is_null()) << json;
}
