/**
 * @file MatchPolicyTest.cpp
 *
 * mcsda match --policy / --opponent-policy: the policy lands in the given team's defender and no
 * other robot; giving the scenario's own policy changes nothing, another one changes the match;
 * a missing file, or a team whose scenario does not play MCSDADefenderCard, is refused (exit 2);
 * a head-to-head match is logged with its searches; --held-out refuses a used seed of a series.
 */

#include "Learning/Policy/PolicyFile.h"
#include "Learning/Training/LearnerPolicy.h"
#include "Platform/File.h"
#include "Unit/CommandTestSupport.h"
#include "Unit/Learning/Training/TrainingTestSupport.h"
#include "Unit/TemporaryFolder.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace TrainingTestSupport;

namespace
{
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";

  /** The JSON of two 20-second matches of MCSDA against MCSDA with more options; "" (and a failure) if it fails. */
  std::string series(const std::vector<std::string>& more)
  {
    std::vector<std::string> arguments = {"--learner", "MCSDA", "--opponent", "MCSDA", "--matches", "2", "--duration", "20", "--seed", "100001", "--config", config, "--quiet", "--json", "-"};
    arguments.insert(arguments.end(), more.begin(), more.end());
    std::string out, err;
    EXPECT_EQ(runCommand("match", arguments, out, err), 0) << err;
    return out;
  }
}

TEST(MatchPolicyTest, ThePolicyLandsInTheTeamsDefenderOnly)
{
  MatchSetup setup;
  setup.configDirectory = configDirectory();
  setup.scenarios = {"MCSDA", "MCSDA"};
  Match match(setup, model());
  const DefenderPolicy right = constant(DefenderAction::moveRight);
  installDefenderPolicy(match, 1, right);
  const int defender = model().robotIndex(1, model().defenderNumber);
  for(int robot = 0; robot < match.state().robotCount; ++robot)
  {
    const std::string installed = PolicyFile::text(match.robot(robot).process().get<DefenderPolicy>("DefenderPolicy"));
    if(robot == defender)
      EXPECT_EQ(installed, PolicyFile::text(right));
    else
      EXPECT_NE(installed, PolicyFile::text(right)) << "robot " << robot;
  }
}

TEST(MatchPolicyTest, TheScenariosOwnPolicyChangesNothingAnotherChangesTheMatch)
{
  const TemporaryFolder folder;
  PolicyFile::write(folder.path("right.cfg"), constant(DefenderAction::moveRight));
  const std::string plain = series({});
  EXPECT_EQ(series({"--policy", config + "/Policies/mcsdaDefender.cfg", "--opponent-policy", config + "/Policies/mcsdaDefender.cfg"}), plain)
    << "the policy the scenario loads, installed after the first frame";
  const std::string learner = series({"--policy", folder.path("right.cfg")}), opponent = series({"--opponent-policy", folder.path("right.cfg")});
  EXPECT_NE(learner, plain);
  EXPECT_NE(opponent, plain);
  EXPECT_NE(learner, opponent);
}

TEST(MatchPolicyTest, AMissingFileOrAScenarioWithoutTheCardIsRefused)
{
  const TemporaryFolder folder;
  std::string out, err;
  EXPECT_EQ(runCommand("match", {"--learner", "MCSDA", "--policy", folder.path("missing.cfg"), "--config", config, "--quiet"}, out, err), CommandLine::badInput);
  EXPECT_NE(err.find("mcsda match: --policy: "), std::string::npos) << err;
  EXPECT_NE(err.find(folder.path("missing.cfg")), std::string::npos) << err;
  EXPECT_EQ(runCommand("match", {"--learner", "MCSDA", "--opponent", "DirectAttack", "--opponent-policy", config + "/Policies/mcsdaImitation.cfg", "--config", config, "--quiet"}, out, err),
    CommandLine::badInput);
  EXPECT_NE(err.find("mcsda match: --opponent-policy: team 2's scenario 'DirectAttack' does not play MCSDADefenderCard"), std::string::npos) << err;
}

TEST(MatchPolicyTest, AHeadToHeadMatchIsLoggedWithItsSearches)
{
  const TemporaryFolder folder;
  PolicyFile::write(folder.path("right.cfg"), constant(DefenderAction::moveRight));
  std::string out, err;
  ASSERT_EQ(runCommand("match", {"--learner", "MCSDA", "--opponent", "MCSDA", "--policy", config + "/Policies/mcsdaIteration500.cfg", "--opponent-policy", folder.path("right.cfg"), "--seed", "100001", "--duration", "30", "--search", "--log", folder.path("h.log"), "--config", config, "--quiet", "--json", "-"},
              out, err),
    0)
    << err;
  EXPECT_TRUE(File::exists(folder.path("h.log")));
  const nlohmann::json json = nlohmann::json::parse(out);
  EXPECT_GT(json["searches"]["decisions"].get<int>(), 0) << out;
}

TEST(MatchPolicyTest, HeldOutRefusesAUsedSeedOfASeries)
{
  std::string out, err;
  EXPECT_EQ(runCommand("match", {"--held-out", "--seed", "5019", "--matches", "3", "--config", config, "--quiet"}, out, err), CommandLine::badInput);
  EXPECT_NE(err.find("mcsda match: --held-out: seed 5019 is one of the seeds 5001-5020 used for the check against the other opponent style"), std::string::npos) << err;
}
