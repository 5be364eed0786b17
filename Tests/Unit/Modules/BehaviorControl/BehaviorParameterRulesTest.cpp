/**
 * @file BehaviorParameterRulesTest.cpp
 *
 * The host's behaviour parameters are checked when they are loaded: a value out of range in a
 * card's, a skill's or a module's .cfg file is a ConfigError "file:line: attribute 'x': <value>
 * must be <rule>"; every shipped scenario passes the rules.
 */

#include "Unit/ModifiedConfig.h"
#include "Modules/BehaviorControl/BaselineTeamBehaviorControl/BaselineTeamBehaviorControl.h"
#include "Modules/BehaviorControl/BehaviorControl/BehaviorControl.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/BehaviorControl/Framework/Skill/Skill.h"
#include "Tools/Global.h"
#include "Tools/Module/Blackboard.h"
#include "Tools/Settings.h"
#include "Tools/Streams/SimpleMap.h"
#include <gtest/gtest.h>
#include <string>

namespace
{
  /** Creates the skills and cards of a robot playing a scenario; returns the ConfigError's text, "" if none. */
  std::string behaviorError(const std::string& configDirectory, const std::string& scenario = "Default")
  {
    Settings settings;
    settings.scenario = scenario;
    Global::Scope globalScope(settings, configDirectory);
    Blackboard blackboard;
    Blackboard::Scope blackboardScope(blackboard);
    try
    {
      SkillRegistry skills({}, "skills.cfg");
      SkillRegistry::Scope skillScope(skills);
      CardRegistry cards;
    }
    catch(const ConfigError& error)
    {
      return error.what();
    }
    return "";
  }

  /** The ConfigError's text when the module is created, "" if none. */
  template<typename Module> std::string moduleError(const std::string& configDirectory)
  {
    Settings settings;
    Global::Scope globalScope(settings, configDirectory);
    Blackboard blackboard;
    Blackboard::Scope blackboardScope(blackboard);
    try
    {
      Module module;
    }
    catch(const ConfigError& error)
    {
      return error.what();
    }
    return "";
  }

  std::string teamBehaviorError(const std::string& configDirectory)
  {
    return moduleError<BaselineTeamBehaviorControl>(configDirectory);
  }
}

TEST(BehaviorParameterRulesTest, ShippedScenariosPassTheRules)
{
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";
  for(const char* scenario : {"Default", "DirectAttack", "PassingAttack", "DeepDefense", "HighPress", "MCSDA"})
    EXPECT_EQ(behaviorError(config, scenario), "") << scenario;
  EXPECT_EQ(teamBehaviorError(config), "");
}

TEST(BehaviorParameterRulesTest, CardParameterOutOfRangeIsAnErrorAtItsLine)
{
  ModifiedConfig config;
  const std::string file = "Scenarios/Default/BehaviorControl/baselineDefenderCard.cfg";
  const int radiusLine = config.set(file, "clearRadius", "-1000");
  const int rangeLine = config.set(file, "goalDistance", "{min = 4000"); // the rest of the line: "; max = 3500;};"
  EXPECT_EQ(behaviorError(config.directory()),
    config.file(file) + ":" + std::to_string(rangeLine) + ": attribute 'goalDistance.max': 3500 must be >= 4000\n" + config.file(file) + ":" +
      std::to_string(radiusLine) + ": attribute 'clearRadius': -1000 must be >= 0");
}

TEST(BehaviorParameterRulesTest, ScenarioOverrideIsChecked)
{
  ModifiedConfig config;
  const std::string file = "Scenarios/PassingAttack/BehaviorControl/baselineStrikerCard.cfg";
  const int line = config.set(file, "walkSpeed", "1.5");
  EXPECT_EQ(behaviorError(config.directory(), "PassingAttack"), config.file(file) + ":" + std::to_string(line) + ": attribute 'walkSpeed': 1.5 must be within [0, 1]");
  EXPECT_EQ(behaviorError(config.directory(), "Default"), "") << "the Default striker is another file";
}

TEST(BehaviorParameterRulesTest, SkillParameterOutOfRangeIsAnErrorAtItsLine)
{
  ModifiedConfig config;
  const std::string file = "Scenarios/Default/BehaviorControl/armObstacleAvoidanceImpl.cfg";
  const int line = config.set(file, "deadTime", "-500");
  EXPECT_EQ(behaviorError(config.directory()), config.file(file) + ":" + std::to_string(line) + ": attribute 'deadTime': -500 must be >= 0");
}

TEST(BehaviorParameterRulesTest, ModuleParameterOutOfRangeIsAnErrorAtItsLine)
{
  ModifiedConfig config;
  const std::string file = "Scenarios/Default/baselineTeamBehaviorControl.cfg";
  const int line = config.set(file, "hysteresis", "-400");
  EXPECT_EQ(teamBehaviorError(config.directory()), config.file(file) + ":" + std::to_string(line) + ": attribute 'hysteresis': -400 must be >= 0");
}

TEST(BehaviorParameterRulesTest, RootCardAndSkillChoicesAreNamesThereAreAtTheirLines)
{
  const std::string shipped = std::string(MCSDA_SOURCE_DIR) + "/Config";
  EXPECT_EQ(moduleError<BehaviorControl>(shipped), "");
  {
    ModifiedConfig config;
    const std::string file = "Scenarios/Default/behaviorControl.cfg";
    const int line = config.set(file, "rootCard", "NoSuchCard");
    const std::string error = moduleError<BehaviorControl>(config.directory());
    EXPECT_EQ(error.rfind(config.file(file) + ":" + std::to_string(line) + ": attribute 'rootCard': 'NoSuchCard' must be one of: ", 0), 0u) << error;
    EXPECT_NE(error.find("GameControlCard"), std::string::npos) << error;
  }
  {
    // No skill of this host has several implementations, so no choice is one.
    ModifiedConfig config;
    const std::string file = "Scenarios/Default/BehaviorControl/skills.cfg";
    const int line = config.set(file, "skillImplementations", "[{skill = Stand; implementation = StandImpl;}]");
    EXPECT_EQ(moduleError<BehaviorControl>(config.directory()),
      config.file(file) + ":" + std::to_string(line) + ": attribute 'skillImplementations[0].skill': 'Stand' must be one of a list that is empty here");
  }
}
