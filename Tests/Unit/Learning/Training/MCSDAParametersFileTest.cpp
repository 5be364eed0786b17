/**
 * @file MCSDAParametersFileTest.cpp
 *
 * The trainer's files are range-checked where they are read, with file:line: mcsda.cfg, the
 * defender's decisionPeriod and motion, a rollout back-end's file; `match --search` and `train`
 * reject the same bad mcsda.cfg with the same message (train here, match --search by its reader).
 */

#include "Unit/CommandTestSupport.h"
#include "Unit/ModifiedConfig.h"
#include "Unit/Tools/FrameworkTestSupport.h"
#include "Learning/Training/MCSDAParametersFile.h"
#include "Learning/Training/Rollouts/RolloutBackend.h"
#include <gtest/gtest.h>
#include <fstream>

using FrameworkTest::contains;
using FrameworkTest::errorOf;

namespace
{
  /** The error of reading mcsda.cfg with one attribute of one file changed, and the changed line's "file:line". */
  std::string readError(const std::string& file, const std::string& attribute, const std::string& value, std::string& at)
  {
    ModifiedConfig config;
    at = config.file(file) + ":" + std::to_string(config.set(file, attribute, value));
    MCSDAParameters parameters;
    return errorOf<ConfigError>([&] { readMCSDAParameters(config.directory(), config.file("Learning/mcsda.cfg"), parameters); });
  }

  void expectError(const std::string& file, const std::string& attribute, const std::string& value, const std::string& problem, const std::string& path = "")
  {
    std::string at;
    const std::string error = readError(file, attribute, value, at);
    EXPECT_EQ(error, at + ": attribute '" + (path.empty() ? attribute : path) + "': " + problem);
  }
}

TEST(MCSDAParametersFileTest, McsdaCfgRanges)
{
  expectError("Learning/mcsda.cfg", "horizon", "0", "0 must be >= 1");
  expectError("Learning/mcsda.cfg", "rollInSteps", "-3", "-3 must be >= 1");
  expectError("Learning/mcsda.cfg", "simulations", "0", "0 must be >= 1");
  expectError("Learning/mcsda.cfg", "iterations", "-1", "-1 must be >= 0");
  expectError("Learning/mcsda.cfg", "classifier", "bogus", "'bogus' must be one of: tree, forest");
  expectError("Learning/mcsda.cfg", "classifier", "knn", "'knn' must be one of: tree, forest");
  expectError("Learning/mcsda.cfg", "backend", "bogus", "'bogus' must be one of: " + RolloutBackends::listed());
  expectError("Learning/mcsda.cfg", "ballPositionNoise", "-1", "-1 must be >= 0");
  expectError("Learning/mcsda.cfg", "ballPositionNoise", "nan", "'nan' is not a finite number");
  expectError("Learning/mcsda.cfg", "ballVelocityNoise", "inf", "'inf' is not a finite number");
}

TEST(MCSDAParametersFileTest, DecisionPeriodAndMotionAreBlamedOnTheirLines)
{
  expectError("Scenarios/Default/defenderActionProvider.cfg", "decisionPeriod", "0", "0 must be within [1, 60000]");
  expectError("Scenarios/Default/defenderActionProvider.cfg", "decisionPeriod", "-500", "-500 must be within [1, 60000]");
  expectError("Scenarios/Default/BehaviorControl/mcsdaDefenderCard.cfg", "walkSpeed", "2", "2 must be within (0, 1]", "motion.walkSpeed");
  expectError("Scenarios/Default/BehaviorControl/mcsdaDefenderCard.cfg", "walkSpeed", "nan", "'nan' is not a finite number", "motion.walkSpeed");
  expectError("Scenarios/Default/BehaviorControl/mcsdaDefenderCard.cfg", "turnGain", "-1", "-1 must be >= 0", "motion.turnGain");
}

TEST(MCSDAParametersFileTest, RolloutFileRanges)
{
  for(const auto& [value, problem] : {std::pair<std::string, std::string>{"nan", "'nan' is not a finite number"}, {"1.5", "1.5 must be within [0, 1]"}})
  {
    ModifiedConfig config;
    const std::string file = config.file("Learning/Rollouts/simplified.cfg");
    const int line = config.set("Learning/Rollouts/simplified.cfg", "kickProbability", value);
    EXPECT_EQ(errorOf<ConfigError>([&] { RolloutBackends::create("simplified", RolloutSettings(), config.file("Learning/Rollouts")); }),
      file + ":" + std::to_string(line) + ": attribute 'kickProbability': " + problem);
  }
}

TEST(MCSDAParametersFileTest, TrainRejectsWhatMatchSearchRejects)
{
  // match --search (in the rendering commands, not in this binary) reads mcsda.cfg with
  // readMCSDAParameters too: train must give exactly that function's message.
  ModifiedConfig config;
  const int line = config.set("Learning/mcsda.cfg", "horizon", "0");
  const std::string message = config.file("Learning/mcsda.cfg") + ":" + std::to_string(line) + ": attribute 'horizon': 0 must be >= 1";
  MCSDAParameters parameters;
  EXPECT_EQ(errorOf<ConfigError>([&] { readMCSDAParameters(config.directory(), config.file("Learning/mcsda.cfg"), parameters); }), message);
  TemporaryFolder work;
  std::string out, err;
  EXPECT_EQ(runCommand("train", {"--config", config.directory(), "--work", work / "training", "--policies", work / "policies", "--quiet"}, out, err), 2);
  EXPECT_TRUE(contains(err, message + "\n")) << err;
}

TEST(MCSDAParametersFileTest, PresetsReplaceOnlyTheirAttributes)
{
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";
  MCSDAParameters base, paper, goalSide;
  ASSERT_TRUE(readMCSDAParameters(config, config + "/Learning/mcsda.cfg", base));
  paper = goalSide = base;
  ASSERT_TRUE(readMCSDAPreset(config, presetFile(config, "paper"), paper));
  ASSERT_TRUE(readMCSDAPreset(config, presetFile(config, "goalSide"), goalSide));
  // The paper's preset is mcsda.cfg: the same values, byte for byte as the checkpoint stores them.
  EXPECT_EQ(paper.reward.ballProximity, 1.f);
  EXPECT_EQ(paper.reward.goalSide, 0.f);
  EXPECT_EQ(paper.horizon, base.horizon);
  EXPECT_EQ(paper.backend, base.backend);
  // goalSide changes the reward, the features and the classifier only.
  EXPECT_EQ(goalSide.reward.ballProximity, 0.f);
  EXPECT_EQ(goalSide.reward.goalSide, 1.f);
  EXPECT_EQ(goalSide.features, "goalLine");
  EXPECT_EQ(goalSide.classifier, "forest");
  EXPECT_EQ(goalSide.maxDepth, 16);
  EXPECT_EQ(paper.features, "paper");
  EXPECT_EQ(paper.classifier, "tree");
  EXPECT_EQ(goalSide.trees, base.trees);
  EXPECT_EQ(goalSide.horizon, base.horizon);
  EXPECT_EQ(goalSide.simulations, base.simulations);
  EXPECT_EQ(goalSide.iterations, base.iterations);
  EXPECT_EQ(goalSide.backend, base.backend);
  EXPECT_EQ(goalSide.opponentScenario, base.opponentScenario);
  EXPECT_EQ(goalSide.decisionPeriod, base.decisionPeriod);
  EXPECT_EQ(presetNames(config), (std::vector<std::string>{"goalSide", "paper"}));
  EXPECT_EQ(presetFile(config, "goalSide"), config + "/Learning/Presets/goalSide.cfg");
  EXPECT_EQ(presetFile(config, "my/own.cfg"), "my/own.cfg");
}

TEST(MCSDAParametersFileTest, BadPresetsAreBlamedOnTheirLines)
{
  TemporaryFolder folder;
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";
  const auto presetError = [&](const std::string& text) {
    const std::string file = folder / "preset.cfg";
    std::ofstream(file, std::ios::binary) << text;
    MCSDAParameters parameters;
    EXPECT_TRUE(readMCSDAParameters(config, config + "/Learning/mcsda.cfg", parameters));
    return errorOf<ConfigError>([&] { readMCSDAPreset(config, file, parameters); });
  };
  const std::string file = folder / "preset.cfg";
  EXPECT_EQ(presetError("// a comment\nhorizon = 0;\n"), file + ":2: attribute 'horizon': 0 must be >= 1");
  EXPECT_EQ(presetError("horizon = 3;\nhorizont = 4;\n"), file + ":2: unknown attribute 'horizont'");
  // A record is read whole: a reward with one term is an error, not a half-changed reward.
  EXPECT_TRUE(contains(presetError("reward = {goalSide = 1;};\n"), "missing attribute 'reward.ballProximity'"));
  EXPECT_TRUE(contains(presetError("backend = bogus;\n"), file + ":1: attribute 'backend': 'bogus' must be one of: "));
  MCSDAParameters parameters;
  EXPECT_FALSE(readMCSDAPreset(config, folder / "none.cfg", parameters));
}

TEST(MCSDAParametersFileTest, TrainNamesTheKnownPresets)
{
  TemporaryFolder work;
  std::string out, err;
  EXPECT_EQ(runCommand("train", {"--preset", "nosuch", "--work", work / "training", "--quiet"}, out, err), 2);
  EXPECT_TRUE(contains(err, "mcsda train: no preset 'nosuch' (")) << err;
  EXPECT_TRUE(contains(err, "there are: goalSide, paper)")) << err;
}
