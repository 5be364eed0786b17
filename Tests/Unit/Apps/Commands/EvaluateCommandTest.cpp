/**
 * @file EvaluateCommandTest.cpp
 *
 * mcsda evaluate does not over-claim: from one match it gives no interval and no verdict (n/a in
 * the text, null in the JSON). --baseline-learner plays the baseline's matches with another team on
 * the same seeds; --play-search lets the defender play its searches' best actions.
 */

#include "Unit/CommandTestSupport.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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

namespace
{
  nlohmann::json evaluateJson(const std::vector<std::string>& arguments)
  {
    std::vector<std::string> all = arguments;
    all.insert(all.end(), {"--matches", "2", "--duration", "30", "--config", config, "--quiet", "--json", "-"});
    std::string out, err;
    EXPECT_EQ(runCommand("evaluate", all, out, err), 0) << err;
    return nlohmann::json::parse(out);
  }
}

TEST(EvaluateCommandTest, TheBaselineCanPlayInAnotherTeamOnTheSameSeeds)
{
  const std::string imitation = config + "/Policies/mcsdaImitation.cfg";
  // The card's team: its defender plays BaselineDefenderCard, whatever policy it is given.
  const nlohmann::json card = evaluateJson({policy, "--learner", "Default"});
  const nlohmann::json mixed = evaluateJson({policy, "--baseline", imitation, "--baseline-learner", "Default"});
  const nlohmann::json learned = evaluateJson({policy, "--baseline", imitation});
  EXPECT_EQ(mixed["policies"][0]["reward"], card["policies"][0]["reward"]) << "the baseline's matches are the card team's";
  EXPECT_EQ(mixed["policies"][0]["goalsConceded"], card["policies"][0]["goalsConceded"]);
  EXPECT_EQ(mixed["policies"][1]["reward"], learned["policies"][1]["reward"]) << "the policy's are the MCSDA team's";
  EXPECT_NE(mixed["policies"][0]["reward"], learned["policies"][0]["reward"]);
  std::string out, err;
  EXPECT_EQ(runCommand("evaluate", {policy, "--baseline-learner", "Nobody", "--config", config, "--quiet"}, out, err), 2);
  EXPECT_NE(err.find("mcsda evaluate: --baseline-learner: no scenario 'Nobody'"), std::string::npos) << err;
}

TEST(EvaluateCommandTest, PlaySearchLetsTheDefenderPlayTheSearchesBestActions)
{
  const std::string imitation = config + "/Policies/mcsdaImitation.cfg";
  const nlohmann::json policyPlays = evaluateJson({policy, "--baseline", imitation, "--search"});
  const nlohmann::json searchPlays = evaluateJson({policy, "--baseline", imitation, "--search", "--play-search"});
  // The searches' actions, not the policies': other matches, the same ones again for the same seeds.
  EXPECT_NE(searchPlays["policies"][0]["reward"], policyPlays["policies"][0]["reward"]);
  EXPECT_EQ(searchPlays["policies"][0]["reward"], evaluateJson({policy, "--baseline", imitation, "--search", "--play-search"})["policies"][0]["reward"]);
  std::string out, err;
  EXPECT_EQ(runCommand("evaluate", {policy, "--play-search", "--config", config, "--quiet"}, out, err), 2) << "needs --search";
}
