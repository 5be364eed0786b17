/**
 * @file BaselineKickOffAndScenariosTest.cpp
 *
 * The baseline ready state (every player walks to a legal kick-off pose) and the two opponent
 * styles, the scenarios DirectAttack and PassingAttack, against the Default scenario.
 */

#include "Unit/Modules/BehaviorControl/BaselineTestSupport.h"
#include <gtest/gtest.h>

namespace
{
  /** The kick-off pose a player walks to from the left sideline in the ready state (field coordinates). */
  Pose2f kickoffTarget(int number, bool ownKickoff)
  {
    BaselineRobot robot(number);
    robot.setPose(Pose2f(-90_deg, -4000.f + 700.f * static_cast<float>(number), 3000.f));
    robot.gameInfo().state = STATE_READY;
    robot.gameInfo().kickingTeam = ownKickoff ? BaselineRobot::ownTeam : BaselineRobot::opponentTeam;
    robot.play();
    EXPECT_EQ(robot.card(), "BaselinePositionForKickOffCard");
    EXPECT_EQ(robot.behavior().activity, BehaviorStatus::codeReleasePositionForKickOff);
    EXPECT_EQ(robot.motion().motion, MotionRequest::walkToPose);
    return robot.walkTargetOnField();
  }

  /** The walk-to-ball-and-kick request of player 3 alone with the ball 0.5 m ahead at (-1500, 0). */
  MotionRequest strikerKick(const std::string& scenario, std::string& card)
  {
    BaselineRobot striker(3, scenario);
    striker.setPose(Pose2f(0.f, -2000.f, 0.f));
    striker.seeBall(Vector2f(-1500.f, 0.f));
    striker.play();
    card = striker.card();
    return striker.motion();
  }

  /** The walk target of supporter 1 (player 4) with the ball at the centre spot. */
  Vector2f supporterTarget(const std::string& scenario)
  {
    BaselineRobot supporter(4, scenario);
    supporter.setPose(Pose2f(0.f, -2000.f, 1000.f));
    supporter.seeBall(Vector2f::Zero());
    supporter.addTeammate(2, Pose2f(0.f, -3000.f, 0.f), false);
    supporter.addTeammate(3, Pose2f(0.f, -600.f, 0.f));
    supporter.play();
    EXPECT_EQ(supporter.role().role, PlayerRole::supporter1);
    return supporter.walkTargetOnField().translation;
  }
}

TEST(BaselinePositionForKickOff, EveryPlayerWalksToALegalPoseInItsOwnHalf)
{
  int insideCentreCircle = 0;
  for(int number = 1; number <= 5; ++number)
  {
    const Pose2f own = kickoffTarget(number, true);
    const Pose2f opponent = kickoffTarget(number, false);
    EXPECT_LT(own.translation.x(), 0.f) << number;
    EXPECT_LT(opponent.translation.x(), 0.f) << number;
    EXPECT_GT(opponent.translation.norm(), 750.f + 100.f) << number;
    if(own.translation.norm() < 750.f)
      ++insideCentreCircle;
  }
  EXPECT_EQ(insideCentreCircle, 1); // the attacker next to the centre spot
  EXPECT_NEAR(kickoffTarget(1, false).translation.x(), -4250.f, 1.f);
  EXPECT_NEAR(kickoffTarget(3, true).translation.x(), -250.f, 1.f);
}

TEST(BaselineScenarios, TheStylesDifferInTheStrikersKick)
{
  std::string card;
  const MotionRequest defaultKick = strikerKick("Default", card);
  EXPECT_EQ(card, "BaselineStrikerCard/advance");
  EXPECT_EQ(defaultKick.kickType, KickInfo::walkForwardsLeft);
  EXPECT_NEAR(defaultKick.walkSpeed.translation.x(), 1.f, 1e-5f);

  // DirectAttack: a long forward fast kick at the goal from 6 m, at full speed.
  const MotionRequest direct = strikerKick("DirectAttack", card);
  EXPECT_EQ(card, "BaselineStrikerCard/kickAtGoal");
  EXPECT_EQ(direct.motion, MotionRequest::walkToBallAndKick);
  EXPECT_EQ(direct.kickType, KickInfo::forwardFastLeft);
  EXPECT_NEAR(direct.kickPower, 1.f, 1e-5f);
  EXPECT_NEAR(direct.walkSpeed.translation.x(), 1.f, 1e-5f);

  // PassingAttack: a walk kick towards the goal (nobody to pass to), slower.
  const MotionRequest passing = strikerKick("PassingAttack", card);
  EXPECT_EQ(card, "BaselineStrikerCard/advance");
  EXPECT_EQ(passing.kickType, KickInfo::walkForwardsLeft);
  EXPECT_NEAR(passing.walkSpeed.translation.x(), 0.9f, 1e-5f);
}

TEST(BaselineScenarios, PassingAttackSupportersSpreadOutAheadOfTheBall)
{
  const Vector2f defaultTarget = supporterTarget("Default");
  const Vector2f passingTarget = supporterTarget("PassingAttack");
  EXPECT_LT(defaultTarget.x(), 0.f);
  EXPECT_GT(passingTarget.x(), 1000.f);
  EXPECT_GT(std::abs(passingTarget.y()), std::abs(defaultTarget.y()));
}

TEST(BaselineScenarios, OnlyDifferingFilesAreInTheScenarioFolders)
{
  // Everything else (threads.cfg, decks, the other cards) comes from Scenarios/Default.
  BaselineRobot direct(3, "DirectAttack");
  EXPECT_NE(direct.robot.getThreadsFile().find("Scenarios/Default/threads.cfg"), std::string::npos);
}
