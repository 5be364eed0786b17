/**
 * @file HeadToHeadCommandTest.cpp
 *
 * mcsda evaluate --head-to-head: two identical policies over a few seeds give paired differences
 * whose intervals contain 0 (exactly 0: a seed's second match is its first with the roles
 * swapped), each seed played once per side; both teams default to MCSDA; bad input (a missing
 * or malformed policy, an unknown scenario, an option of the other mode) gives exit 2.
 */

#include "Unit/TemporaryFolder.h"
#include "Unit/Apps/Commands/JsonSchemaCheck.h"
#include "Unit/CommandTestSupport.h"
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace
{
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";
  const std::string imitation = config + "/Policies/mcsdaImitation.cfg";

  void expectContainsZero(const nlohmann::json& interval)
  {
    ASSERT_FALSE(interval["low"].is_null()) << interval;
    EXPECT_LE(interval["low"].get<double>(), 0.0) << interval;
    EXPECT_GE(interval["high"].get<double>(), 0.0) << interval;
  }
}

TEST(HeadToHeadCommandTest, IdenticalPoliciesDifferByNothing)
{
  std::string out, err;
  ASSERT_EQ(runCommand("evaluate", {"--head-to-head", imitation, "--baseline", imitation, "--matches", "3", "--seed", "11", "--duration", "20", "--config", config, "--quiet", "--traces", "--json", "-"},
              out, err),
    0)
    << err;
  EXPECT_EQ(JsonSchemaCheck::check(out, "evaluate-head-to-head"), "") << out;
  const nlohmann::json json = nlohmann::json::parse(out);
  EXPECT_EQ(json["mode"], "headToHead");
  EXPECT_EQ(json["matchesPerPolicy"], 6);
  EXPECT_EQ(json["seeds"], nlohmann::json::array({11, 12, 13}));
  EXPECT_EQ(json["scenarios"]["learner"], "MCSDA");
  EXPECT_EQ(json["scenarios"]["baseline"], "MCSDA") << "--opponent defaults to MCSDA in this mode";
  ASSERT_EQ(json["configurations"].size(), 1u);
  const nlohmann::json& c = json["configurations"][0];
  EXPECT_EQ(c["pairs"], 3);
  ASSERT_EQ(c["perMatch"].size(), 6u);
  for(std::size_t m = 0; m < 6; ++m)
  {
    EXPECT_EQ(c["perMatch"][m]["seed"], 11 + m / 2);
    EXPECT_EQ(c["perMatch"][m]["learnerTeam"], m % 2);
    EXPECT_EQ(c["perMatch"][m]["learner"]["trace"].size(), 20u) << "20 s of play";
  }
  expectContainsZero(c["reward"]["difference"]);
  expectContainsZero(c["interceptions"]["difference"]);
  expectContainsZero(c["goals"]["difference"]);
  EXPECT_EQ(c["reward"]["difference"]["count"], 3) << "one difference per seed";
  EXPECT_EQ(c["reward"]["learner"]["count"], 6);
  EXPECT_EQ(c["interceptions"]["learnerSum"], c["interceptions"]["baselineSum"]);
  EXPECT_EQ(c["goals"]["wins"], c["goals"]["losses"]);
  EXPECT_EQ(c["goals"]["learnerSum"], c["goals"]["baselineSum"]);
  EXPECT_NEAR(c["possession"]["learner"]["mean"].get<double>(), c["possession"]["baseline"]["mean"].get<double>(), 1e-12);
}

TEST(HeadToHeadCommandTest, TextHasATableAndAVerdict)
{
  std::string out, err;
  ASSERT_EQ(runCommand("evaluate", {"--head-to-head", imitation, "--baseline", imitation, "--matches", "2", "--duration", "6", "--config", config, "--quiet"}, out, err), 0)
    << err;
  for(const char* text : {"defender's reward", "defender's int. (sum)", "ratio ", "W/D/L ", "possession", "(MCSDA, the POLICY's defender)"})
    EXPECT_NE(out.find(text), std::string::npos) << text << "\n"
                                                 << out;
  EXPECT_NE(out.find(imitation + ": the learner's reward is not different from the baseline's"), std::string::npos) << out;
}

TEST(HeadToHeadCommandTest, BadInputGivesExitTwo)
{
  std::string out, err;
  EXPECT_EQ(runCommand("evaluate", {"--head-to-head", config + "/Policies/none.cfg", "--matches", "1", "--duration", "6", "--config", config, "--quiet"}, out, err), 2);
  EXPECT_NE(err.find("none.cfg"), std::string::npos) << err;
  const TemporaryFolder folder;
  std::ofstream(folder.path("malformed.cfg")) << "x";
  EXPECT_EQ(runCommand("evaluate", {"--head-to-head", imitation, "--baseline", folder.path("malformed.cfg"), "--matches", "1", "--config", config, "--quiet"}, out, err), 2);
  EXPECT_NE(err.find("malformed.cfg:"), std::string::npos) << "file:line: " << err;
  EXPECT_EQ(runCommand("evaluate", {"--head-to-head", imitation, "--opponent", "Nobody", "--matches", "1", "--duration", "6", "--config", config, "--quiet"}, out, err), 2);
  EXPECT_NE(err.find("Nobody"), std::string::npos) << err;
  EXPECT_EQ(runCommand("evaluate", {"--head-to-head", imitation, "--search", "--matches", "1", "--config", config, "--quiet"}, out, err), 2) << "--search is not for this mode";
  EXPECT_EQ(runCommand("evaluate", {imitation, "--traces", "--matches", "1", "--config", config, "--quiet"}, out, err), 2) << "--traces needs --head-to-head";
}
