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
