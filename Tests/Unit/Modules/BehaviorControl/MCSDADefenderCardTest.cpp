/**
 * @file MCSDADefenderCardTest.cpp
 *
 * Tests of the MCSDA defender on the shipped configuration (scenario MCSDA, the starting
 * policy): the card plays for the defender in PLAYING, executes the policy's action along the
 * field axes while facing the ball, keeps it for a decision period, clears a close ball, and the
 * one-line deck change is all that separates the scenarios; parameters out of range are reported
 * and clipped.
 */

#include "Unit/Modules/BehaviorControl/BaselineTestSupport.h"
#include "Unit/ModifiedConfig.h"
#include "Unit/TemporaryFolder.h"
#include "Representations/BehaviorControl/DefenderAction.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "Representations/BehaviorControl/DefenderRole.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace
{
  std::string readFile(const std::string& path)
  {
    std::ifstream stream(path);
    std::stringstream text;
    text << stream.rdbuf();
    return text.str();
  }
}

TEST(MCSDADefenderCardTest, ExecutesThePolicysActionAlongTheFieldAxes)
{
  BaselineRobot defender(2, "MCSDA");
  defender.setPose(Pose2f(0.f, -2000.f, 0.f));
  defender.seeBall(Vector2f(0.f, 2000.f)); // to the left, far: the starting policy moves left
  defender.play();
  EXPECT_EQ(defender.card(), "MCSDADefenderCard/followPolicy");
  EXPECT_EQ(defender.behavior().activity, BehaviorStatus::mcsdaDefender);
  const DefenderAction& decision = defender.robot.get<DefenderAction>("DefenderAction");
  EXPECT_EQ(decision.chosenAction, DefenderAction::moveLeft);
  EXPECT_EQ(decision.features.ball, Vector2f(0.f, 2000.f));
  EXPECT_EQ(defender.motion().motion, MotionRequest::walkAtRelativeSpeed);
  EXPECT_NEAR(defender.motion().walkSpeed.translation.x(), 0.f, 1e-4f);
  EXPECT_NEAR(defender.motion().walkSpeed.translation.y(), 1.f, 1e-4f);
  EXPECT_GT(defender.motion().walkSpeed.rotation, 0.f) << "turns towards the ball on its left";

  // The action lasts the decision period (500 ms), then the policy decides again.
  defender.seeBall(Vector2f(0.f, -2000.f));
  defender.play(5);
  EXPECT_EQ(decision.chosenAction, DefenderAction::moveLeft);
  defender.play(12);
  EXPECT_EQ(decision.chosenAction, DefenderAction::moveRight);
  EXPECT_LT(defender.motion().walkSpeed.translation.y(), 0.f);
}

TEST(MCSDADefenderCardTest, MovesInFieldDirectionsWhateverItFaces)
{
  BaselineRobot defender(2, "MCSDA");
  defender.setPose(Pose2f(pi_2, -2000.f, 0.f)); // facing left
  defender.seeBall(Vector2f(-3200.f, 0.f)); // deep in the own half: fall back (moveDown, -x)
  defender.play();
  EXPECT_EQ(defender.robot.get<DefenderAction>("DefenderAction").chosenAction, DefenderAction::moveDown);
  // -x in the field is +y relative to a robot that faces +y.
  EXPECT_NEAR(defender.motion().walkSpeed.translation.x(), 0.f, 1e-4f);
  EXPECT_NEAR(defender.motion().walkSpeed.translation.y(), 1.f, 1e-4f);
}

TEST(MCSDADefenderCardTest, ClearsACloseBallAndOnlyPlaysForTheDefender)
{
  BaselineRobot defender(2, "MCSDA");
  defender.setPose(Pose2f(0.f, -2000.f, 0.f));
  defender.seeBall(Vector2f(-1700.f, 100.f));
  defender.play();
  EXPECT_EQ(defender.card(), "MCSDADefenderCard/clearBall");
  EXPECT_EQ(defender.motion().motion, MotionRequest::walkToBallAndKick);
  defender.seeBall(Vector2f(0.f, 2000.f));
  defender.play();
  EXPECT_EQ(defender.card(), "MCSDADefenderCard/followPolicy");

  BaselineRobot other(4, "MCSDA");
  other.setPose(Pose2f(0.f, -2000.f, 0.f));
  other.seeBall(Vector2f(0.f, 2000.f));
  other.play();
  EXPECT_EQ(other.card().rfind("MCSDADefenderCard", 0), std::string::npos) << other.card();
}

TEST(MCSDADefenderCardTest, OnlyTheDefenderHasTheRoleAndLoadsThePolicy)
{
  BaselineRobot defender(2, "MCSDA");
  BaselineRobot other(4, "MCSDA");
  defender.play();
  other.play();
  EXPECT_TRUE(defender.robot.get<DefenderRole>("DefenderRole").isDefender);
  EXPECT_FALSE(other.robot.get<DefenderRole>("DefenderRole").isDefender);
  EXPECT_EQ(other.robot.get<DefenderRole>("DefenderRole").defenderNumber, 2);
  EXPECT_FALSE(defender.robot.get<DefenderPolicy>("DefenderPolicy").trees.empty()) << "the shipped policy";
  EXPECT_TRUE(other.robot.get<DefenderPolicy>("DefenderPolicy").trees.empty()) << "not read where the card does not play";
}

TEST(MCSDADefenderCardTest, TheDefenderNumberMovesTheRoleTheCardAndThePolicy)
{
  ModifiedConfig config;
  config.set("Scenarios/Default/defenderPolicyProvider.cfg", "defenderNumber", "4");
  BaselineRobot four(4, "MCSDA", config.directory());
  BaselineRobot two(2, "MCSDA", config.directory());
  for(BaselineRobot* robot : {&four, &two})
  {
    robot->setPose(Pose2f(0.f, -2000.f, 0.f));
    robot->seeBall(Vector2f(0.f, 2000.f));
    robot->play();
  }
  EXPECT_EQ(four.card(), "MCSDADefenderCard/followPolicy");
  EXPECT_FALSE(four.robot.get<DefenderPolicy>("DefenderPolicy").trees.empty());
  EXPECT_EQ(two.card().rfind("MCSDADefenderCard", 0), std::string::npos) << two.card();
  EXPECT_TRUE(two.robot.get<DefenderPolicy>("DefenderPolicy").trees.empty());
  EXPECT_EQ(two.role().role, PlayerRole::ballPlayer) << "the role assignment lets player 2 play the ball now";
}

TEST(MCSDADefenderCardTest, TheScenarioIsTheDefaultDeckWithTheDefenderCardReplaced)
{
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config/Scenarios/";
  std::string baseline = readFile(config + "Default/BehaviorControl/gameplayCard.cfg");
  std::string mcsda = readFile(config + "MCSDA/BehaviorControl/gameplayCard.cfg");
  auto decks = [](const std::string& text) { return text.substr(text.find("ownKickoff")); };
  std::string replaced = decks(baseline);
  for(std::size_t at = replaced.find("BaselineDefenderCard"); at != std::string::npos; at = replaced.find("BaselineDefenderCard"))
    replaced.replace(at, std::string("BaselineDefenderCard").size(), "MCSDADefenderCard");
  EXPECT_EQ(decks(mcsda), replaced);
}

TEST(MCSDADefenderCardTest, AnInvalidPolicyIsReportedAndNotFollowed)
{
  // Policies that would move left everywhere, but for a NaN threshold (which the reader refuses)
  // or a leaf whose action is none (which DefenderPolicy::check() refuses).
  struct BadPolicy
  {
    const char* threshold;
    const char* secondLeafAction;
    const char* problem;
  };
  for(const BadPolicy& bad : {BadPolicy{"nan", "moveLeft", "'nan' is not a finite number"}, BadPolicy{"0", "5", "invalid policy: tree 0 node 2"}})
  {
    const TemporaryFolder folder;
    std::filesystem::copy(std::string(MCSDA_SOURCE_DIR) + "/Config", folder.path("Config"), std::filesystem::copy_options::recursive);
    std::ofstream(folder.path("Config/Policies/mcsdaDefender.cfg"), std::ios::trunc)
      << "name = \"bad\";\niteration = 0;\ntrees = [{nodes = [{feature = 3; threshold = " << bad.threshold << "; below = 1; above = 2; action = stand;},"
      << "{feature = -1; threshold = 0; below = 0; above = 0; action = moveLeft;}, {feature = -1; threshold = 0; below = 0; above = 0; action = "
      << bad.secondLeafAction << ";}];}];\n";
    testing::internal::CaptureStderr();
    BaselineRobot defender(2, "MCSDA", folder.path("Config"));
    defender.setPose(Pose2f(0.f, -2000.f, 0.f));
    defender.seeBall(Vector2f(0.f, 2000.f));
    defender.play();
    const std::string errors = testing::internal::GetCapturedStderr();
    EXPECT_NE(errors.find("Error: DefenderPolicyProvider: Policies/mcsdaDefender.cfg: "), std::string::npos) << errors;
    EXPECT_NE(errors.find(bad.problem), std::string::npos) << errors;
    EXPECT_NE(errors.find("; the defender stands instead"), std::string::npos) << errors;
    // The card still plays for the defender, but it stands (only turning to face the ball) instead of acting on the policy.
    EXPECT_EQ(defender.card(), "MCSDADefenderCard/followPolicy");
    EXPECT_EQ(defender.robot.get<DefenderAction>("DefenderAction").chosenAction, DefenderAction::stand);
    if(defender.motion().motion != MotionRequest::stand)
    {
      EXPECT_EQ(defender.motion().motion, MotionRequest::walkAtRelativeSpeed);
      EXPECT_NEAR(defender.motion().walkSpeed.translation.norm(), 0.f, 1e-4f) << "turning on the spot";
    }
  }
}

TEST(MCSDADefenderCardTest, ParametersOutOfRangeAreReportedAndClipped)
{
  ModifiedConfig config;
  const std::string file = "Scenarios/Default/BehaviorControl/mcsdaDefenderCard.cfg";
  config.set("Scenarios/Default/defenderPolicyProvider.cfg", "defenderNumber", "9");
  config.set(file, "clearDistance", "-600");
  config.set(file, "ballSeenTimeout", "-1");
  testing::internal::CaptureStderr();
  BaselineRobot defender(2, "MCSDA", config.directory());
  const std::string errors = testing::internal::GetCapturedStderr();
  EXPECT_EQ(errors,
    "Error: DefenderPolicyProvider: defenderNumber = 9 must be within [1, 6]; no robot is the defender\n"
    "Error: MCSDADefenderCard: clearDistance = -600 must be >= 0 mm; using 0\n"
    "Error: MCSDADefenderCard: ballSeenTimeout = -1 must be >= 0 ms; using 0\n");
  defender.setPose(Pose2f(0.f, -2000.f, 0.f));
  defender.seeBall(Vector2f(0.f, 2000.f));
  defender.play();
  EXPECT_EQ(defender.card().rfind("MCSDADefenderCard", 0), std::string::npos) << "player 2 is not the MCSDA defender";
}
