/**
 * @file DefenderActionProviderTest.cpp
 *
 * On a robot, a decisionPeriod or ballSeenTimeout out of range is reported through the error
 * output and clipped into its range (the plugin cannot refuse to start as the host tools do).
 */

#include "Unit/ModifiedConfig.h"
#include "Modules/BehaviorControl/DefenderActionProvider/DefenderActionProvider.h"
#include "Tools/Global.h"
#include "Tools/Module/Blackboard.h"
#include "Tools/Settings.h"
#include <gtest/gtest.h>

namespace
{
  /** The provider's decisionPeriod and ballSeenTimeout with the file's values changed, and what it reported. */
  std::pair<int, int> constructed(const std::string& decisionPeriod, const std::string& ballSeenTimeout, std::string& errors)
  {
    ModifiedConfig config;
    config.set("Scenarios/Default/defenderActionProvider.cfg", "decisionPeriod", decisionPeriod);
    config.set("Scenarios/Default/defenderActionProvider.cfg", "ballSeenTimeout", ballSeenTimeout);
    Settings settings;
    Global::Scope globalScope(settings, config.directory());
    Blackboard blackboard;
    Blackboard::Scope blackboardScope(blackboard);
    testing::internal::CaptureStderr();
    DefenderActionProvider provider;
    errors = testing::internal::GetCapturedStderr();
    return {provider.decisionPeriod, provider.ballSeenTimeout};
  }
}

TEST(DefenderActionProviderTest, ParametersOutOfRangeAreReportedAndClipped)
{
  std::string errors;
  EXPECT_EQ(constructed("500", "2000", errors), std::make_pair(500, 2000));
  EXPECT_EQ(errors, "");
  EXPECT_EQ(constructed("0", "-1", errors), std::make_pair(1, 0));
  EXPECT_EQ(errors,
    "Error: DefenderActionProvider: decisionPeriod = 0 must be within [1, 60000] ms; using 1\n"
    "Error: DefenderActionProvider: ballSeenTimeout = -1 must be >= 0 ms; using 0\n");
  EXPECT_EQ(constructed("-500", "0", errors).first, 1);
  EXPECT_EQ(constructed("999999", "0", errors).first, 60000);
}
