/**
 * @file SimParameterRulesTest.cpp
 *
 * Every value of the simulation's .cfg files is range-checked when the model is built: values
 * that made the referee hang, NaN and inf in each file, placements outside the field.
 */

#include "Unit/ModifiedConfig.h"
#include "Unit/Tools/FrameworkTestSupport.h"
#include "Simulation/Scene/SceneLoader.h"
#include "Simulation/World/SimModel.h"
#include <gtest/gtest.h>

using FrameworkTest::errorOf;

namespace
{
  /** The error of building the model with one attribute of one file changed ("<nothing thrown>" if none). */
  std::string buildError(const std::string& file, const std::string& attribute, const std::string& value, int* line = nullptr)
  {
    ModifiedConfig config;
    const int at = config.set(file, attribute, value);
    if(line)
      *line = at;
    const std::string error = errorOf<ConfigError>([&] { SimModel::build(SceneLoader::load(config.file("Scenes/Game5vs5.ros2")), config.directory()); });
    // The messages name the copy's files; the tests compare them relative to the copy.
    const std::string prefix = config.directory() + "/";
    std::string relative = error;
    for(std::size_t at = 0; (at = relative.find(prefix, at)) != std::string::npos;)
      relative.erase(at, prefix.size());
    return relative;
  }

  /** Expects the one error "file:line: attribute 'path': value must be rule" (path: the attribute's, if it is in a group). */
  void expected(const std::string& file, const std::string& attribute, const std::string& value, const std::string& rule, const std::string& path = "")
  {
    int line = 0;
    const std::string error = buildError(file, attribute, value, &line);
    EXPECT_EQ(error, file + ":" + std::to_string(line) + ": attribute '" + (path.empty() ? attribute : path) + "': " + value + " must be " + rule);
  }
}

TEST(SimParameterRulesTest, RefereeDurationsThatHungAreErrors)
{
  expected("Simulation/referee.cfg", "initialDuration", "-1", "within [0, 3600000]");
  expected("Simulation/referee.cfg", "readyDuration", "-1", "within [0, 3600000]");
  expected("Simulation/referee.cfg", "setDuration", "-5000", "within [0, 3600000]");
  expected("Simulation/referee.cfg", "readyDuration", "2147483647", "within [0, 3600000]");
  expected("Simulation/referee.cfg", "halfDuration", "0", "within [1, 3600000]");
  expected("Simulation/referee.cfg", "penaltyDuration", "-45000", "within [0, 3600000]");
}

TEST(SimParameterRulesTest, RefereeDistancesAndPlacements)
{
  expected("Simulation/referee.cfg", "setPlayDistance", "-750", ">= 0");
  expected("Simulation/referee.cfg", "leavingFieldMargin", "-1", ">= 0");
  expected("Simulation/referee.cfg", "{x", "99999", "within [-4500, 4500]", "placements[0].x");
}

TEST(SimParameterRulesTest, NanAndInfInEachSimulationFile)
{
  const char* const cases[][2] = {
    {"Simulation/referee.cfg", "setPlayDistance"},
    {"Simulation/match.cfg", "stepDuration"},
    {"Simulation/perception.cfg", "ballNoise"},
    {"Simulation/robot.cfg", "radius"},
    {"Locations/Default/fieldDimensions.cfg", "centerCircleRadius"},
    {"Locations/Default/ballSpecification.cfg", "friction"},
  };
  for(const auto& [file, attribute] : cases)
    for(const std::string value : {"nan", "inf", "-inf"})
    {
      int line = 0;
      std::string error = buildError(file, attribute, value, &line);
      // fieldDimensions.cfg names the value in later attributes, which then report it again.
      error = error.substr(0, error.find('\n'));
      const std::string problem = std::string(attribute) == "stepDuration" ? "' is not an integer" : "' is not a finite number";
      EXPECT_EQ(error, std::string(file) + ":" + std::to_string(line) + ": attribute '" + attribute + "': '" + value + problem);
    }
}

TEST(SimParameterRulesTest, OtherRanges)
{
  expected("Simulation/match.cfg", "behaviorRate", "0", "within [1, 1000]");
  expected("Simulation/match.cfg", "secondTeamNumber", "1", "other than firstTeamNumber");
  expected("Simulation/perception.cfg", "teamMessageDropRate", "1.5", "within [0, 1]");
  expected("Simulation/perception.cfg", "noiseTimeConstant", "0", "> 0");
  expected("Simulation/robot.cfg", "fallProbability", "-0.1", "within [0, 1]");
  expected("Simulation/robot.cfg", "maxForward", "0", "> 0", "walk.maxForward");
  expected("Locations/Default/ballSpecification.cfg", "friction", "0.35", "< 0 (a deceleration in m/s^2)");
  expected("Locations/Default/fieldDimensions.cfg", "centerCircleRadius", "0", "> 0");
}
