/**
 * @file OpponentDefenderObserverParametersTest.cpp
 *
 * On a robot, the observer's parameters out of range are reported through the error output and
 * clipped into their ranges; an actionMapping of the wrong length becomes the identity mapping
 * (for the evaluation's ground truth too).
 */

#include "Unit/ModifiedConfig.h"
#include "Modules/BehaviorControl/OpponentDefenderObserver/OpponentDefenderObserver.h"
#include "Tools/Global.h"
#include "Tools/Module/Blackboard.h"
#include "Tools/Settings.h"
#include <gtest/gtest.h>
#include <memory>
#include <utility>
#include <vector>

namespace
{
  const std::string file = "Scenarios/Default/opponentDefenderObserver.cfg";

  /** The observer constructed from the configuration with some attributes changed, and what it reported. */
  std::unique_ptr<OpponentDefenderObserver> constructed(const std::vector<std::pair<std::string, std::string>>& changes, std::string& errors)
  {
    ModifiedConfig config;
    for(const auto& [attribute, value] : changes)
      config.set(file, attribute, value);
    Settings settings;
    Global::Scope globalScope(settings, config.directory());
    Blackboard blackboard;
    Blackboard::Scope blackboardScope(blackboard);
    testing::internal::CaptureStderr();
    auto observer = std::make_unique<OpponentDefenderObserver>();
    errors = testing::internal::GetCapturedStderr();
    return observer;
  }
}

TEST(OpponentDefenderObserverParametersTest, ShippedParametersAreInRange)
{
  std::string errors;
  const auto observer = constructed({}, errors);
  EXPECT_EQ(errors, "");
  EXPECT_FLOAT_EQ(observer->standSpeed, 60.f);
  EXPECT_EQ(observer->actionMapping.size(), static_cast<std::size_t>(DefenderAction::numOfActions));
}

TEST(OpponentDefenderObserverParametersTest, ParametersOutOfRangeAreReportedAndClipped)
{
  std::string errors;
  const auto observer = constructed({{"standSpeed", "-5"}, {"minSamples", "1"}, {"minIdentified", "1.5"}, {"evidenceDominance", "0.5"}, {"lostTimeout", "-300"}}, errors);
  EXPECT_EQ(errors,
    "Error: OpponentDefenderObserver: standSpeed = -5 must be >= 0 mm/s; using 0\n"
    "Error: OpponentDefenderObserver: evidenceDominance = 0.5 must be >= 1; using 1\n"
    "Error: OpponentDefenderObserver: lostTimeout = -300 must be >= 0 ms; using 0\n"
    "Error: OpponentDefenderObserver: minSamples = 1 must be >= 2; using 2\n"
    "Error: OpponentDefenderObserver: minIdentified = 1.5 must be within [0, 1]; using 1\n");
  EXPECT_FLOAT_EQ(observer->standSpeed, 0.f);
  EXPECT_EQ(observer->minSamples, 2);
  EXPECT_FLOAT_EQ(observer->minIdentified, 1.f);
  EXPECT_FLOAT_EQ(observer->evidenceDominance, 1.f);
  EXPECT_EQ(observer->lostTimeout, 0);
  EXPECT_FLOAT_EQ(observer->keeperDistance, 900.f) << "the values in range stay";
}

TEST(OpponentDefenderObserverParametersTest, ActionMappingOfTheWrongLengthBecomesTheIdentity)
{
  std::string errors;
  const auto observer = constructed({{"actionMapping", "[moveDown, moveUp]"}}, errors);
  EXPECT_EQ(errors, "Error: OpponentDefenderObserver: actionMapping has 2 entries, must have one for each of the 5 actions; using the identity mapping\n");
  ASSERT_EQ(observer->actionMapping.size(), 5u);
  for(int action = 0; action < DefenderAction::numOfActions; ++action)
    EXPECT_EQ(observer->actionMapping[action], static_cast<DefenderAction::Action>(action));
  EXPECT_EQ(OpponentDefenderObserver::usableActionMapping({DefenderAction::moveDown}), observer->actionMapping) << "the evaluation's ground truth maps alike";
  const std::vector<DefenderAction::Action> swapped = {DefenderAction::stand, DefenderAction::moveDown, DefenderAction::moveUp, DefenderAction::moveRight, DefenderAction::moveLeft};
  EXPECT_EQ(OpponentDefenderObserver::usableActionMapping(swapped), swapped);
}
