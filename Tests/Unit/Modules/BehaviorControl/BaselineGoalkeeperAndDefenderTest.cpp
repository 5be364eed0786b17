/**
 * @file BaselineGoalkeeperAndDefenderTest.cpp
 *
 * The baseline goalkeeper and defender in the Default scenario, each run as a whole robot:
 * where they stand relative to ball and goal, when they clear the ball and when they stop.
 */

#include "Unit/Modules/BehaviorControl/BaselineTestSupport.h"
#include "Tools/Math/Geometry.h"
#include <gtest/gtest.h>

namespace
{
  const Vector2f ownGoal(-4500.f, 0.f);
  const Vector2f opponentGoal(4500.f, 0.f);
}

TEST(BaselineGoalkeeper, StandsInFrontOfTheGoalAtTheBallsYClippedToTheGoal)
{
  BaselineRobot keeper(1);
  keeper.setPose(Pose2f(0.f, -4250.f, 0.f));
  keeper.seeBall(Vector2f(-2000.f, -300.f));
  keeper.play();
  EXPECT_EQ(keeper.card(), "BaselineGoalkeeperCard/guardGoal");
  EXPECT_EQ(keeper.behavior().activity, BehaviorStatus::goalkeeper);
  EXPECT_EQ(keeper.motion().motion, MotionRequest::walkToPose);
  Pose2f target = keeper.walkTargetOnField();
  EXPECT_NEAR(target.translation.x(), -4250.f, 1.f);
  EXPECT_NEAR(target.translation.y(), -300.f, 1.f);
  EXPECT_NEAR(target.rotation, (Vector2f(-2000.f, -300.f) - target.translation).angle(), 1e-3f);
  EXPECT_EQ(keeper.head().mode, HeadMotionRequest::targetOnGroundMode); // looks at the ball

  // A ball far to the side: y clipped to 200 mm inside the left post (800 mm).
  keeper.seeBall(Vector2f(-1000.f, 2500.f));
  keeper.play();
  target = keeper.walkTargetOnField();
  EXPECT_NEAR(target.translation.y(), 600.f, 1.f);
  keeper.seeBall(Vector2f(-1000.f, -2500.f));
  keeper.play();
  EXPECT_NEAR(keeper.walkTargetOnField().translation.y(), -600.f, 1.f);
}

TEST(BaselineGoalkeeper, ClearsACloseBallInThePenaltyAreaWithHysteresis)
{
  BaselineRobot keeper(1);
  keeper.setPose(Pose2f(0.f, -4250.f, 0.f));
  keeper.seeBall(Vector2f(-3700.f, 300.f)); // inside the penalty area, 630 mm away
  keeper.play();
  EXPECT_EQ(keeper.card(), "BaselineGoalkeeperCard/clearBall");
  EXPECT_EQ(keeper.motion().motion, MotionRequest::walkToBallAndKick);
  EXPECT_NEAR(keeper.kickDirectionOnField(), (opponentGoal - Vector2f(-3700.f, 300.f)).angle(), 1e-3f);

  // 1150 mm away (clear distance 1000 + hysteresis 300): still clearing; 1400 mm: back to the goal.
  keeper.seeBall(Vector2f(-3100.f, 0.f));
  keeper.play();
  EXPECT_EQ(keeper.card(), "BaselineGoalkeeperCard/clearBall");
  keeper.seeBall(Vector2f(-2850.f, 0.f));
  keeper.play();
  EXPECT_EQ(keeper.card(), "BaselineGoalkeeperCard/guardGoal");
  // 1100 mm away from guarding: not close enough to start clearing again.
  keeper.seeBall(Vector2f(-3150.f, 0.f));
  keeper.play();
  EXPECT_EQ(keeper.card(), "BaselineGoalkeeperCard/guardGoal");
}

TEST(BaselineGoalkeeper, DoesNotClearOutsideThePenaltyAreaOrDuringAnOpponentSetPlay)
{
  BaselineRobot keeper(1);
  keeper.setPose(Pose2f(0.f, -4250.f, 1500.f));
  keeper.seeBall(Vector2f(-4000.f, 2300.f)); // 850 mm away but beside the penalty area
  keeper.play();
  EXPECT_EQ(keeper.card(), "BaselineGoalkeeperCard/guardGoal");

  keeper.setPose(Pose2f(0.f, -4250.f, 0.f));
  keeper.seeBall(Vector2f(-3700.f, 0.f));
  keeper.gameInfo().setPlay = SET_PLAY_CORNER_KICK;
  keeper.gameInfo().kickingTeam = BaselineRobot::opponentTeam;
  keeper.play();
  EXPECT_EQ(keeper.card(), "BaselineGoalkeeperCard/guardGoal");
  keeper.gameInfo().kickingTeam = BaselineRobot::ownTeam;
  keeper.play();
  EXPECT_EQ(keeper.card(), "BaselineGoalkeeperCard/clearBall");
}

TEST(BaselineDefender, StandsOnTheBallGoalLineCloserToTheGoalWhenTheBallIs)
{
  BaselineRobot defender(2);
  defender.setPose(Pose2f(0.f, -3000.f, 0.f));
  float previousDistance = 1e6f;
  for(const Vector2f& ball : {Vector2f(3000.f, -1000.f), Vector2f(0.f, 0.f), Vector2f(-1000.f, 2000.f), Vector2f(-2000.f, -1500.f)})
  {
    defender.seeBall(ball);
    defender.play();
    ASSERT_EQ(defender.card(), "BaselineDefenderCard/position");
    EXPECT_EQ(defender.behavior().activity, BehaviorStatus::defender);
    EXPECT_EQ(defender.role().role, PlayerRole::supporter0);
    const Pose2f target = defender.walkTargetOnField();
    // On the line from the goal centre to the ball, half the ball's distance (at least 1300, at most 3500 mm).
    EXPECT_NEAR(Geometry::getDistanceToLine(Geometry::Line(ownGoal, ball - ownGoal), target.translation), 0.f, 1.f);
    const float distance = (target.translation - ownGoal).norm();
    EXPECT_NEAR(distance, std::min(std::max(0.5f * (ball - ownGoal).norm(), 1300.f), 3500.f), 1.f);
    EXPECT_LT(distance, previousDistance);
    EXPECT_LE(target.translation.x(), -500.f);
    EXPECT_NEAR(target.rotation, (ball - target.translation).angle(), 1e-3f);
    previousDistance = distance;
  }
  // The last ball (-2000, -1500): half-way between the goal centre and the ball.
  EXPECT_NEAR(defender.walkTargetOnField().translation.x(), -3250.f, 1.f);
  EXPECT_NEAR(defender.walkTargetOnField().translation.y(), -750.f, 1.f);
}

TEST(BaselineDefender, ClearsTheBallInItsZoneWithHysteresis)
{
  BaselineRobot defender(2);
  defender.setPose(Pose2f(0.f, -2250.f, 0.f));
  defender.seeBall(Vector2f(-1600.f, 200.f)); // own half, 680 mm away
  defender.play();
  EXPECT_EQ(defender.card(), "BaselineDefenderCard/clearBall");
  EXPECT_EQ(defender.motion().motion, MotionRequest::walkToBallAndKick);
  EXPECT_NEAR(defender.kickDirectionOnField(), (opponentGoal - Vector2f(-1600.f, 200.f)).angle(), 1e-3f);

  defender.seeBall(Vector2f(-1100.f, 0.f)); // 1150 mm: within clear radius + hysteresis
  defender.play();
  EXPECT_EQ(defender.card(), "BaselineDefenderCard/clearBall");
  defender.seeBall(Vector2f(-850.f, 0.f)); // 1400 mm
  defender.play();
  EXPECT_EQ(defender.card(), "BaselineDefenderCard/position");
  defender.seeBall(Vector2f(-1150.f, 0.f)); // 1100 mm: not yet in the zone again
  defender.play();
  EXPECT_EQ(defender.card(), "BaselineDefenderCard/position");

  // A close ball in the opponent half is not its business.
  defender.setPose(Pose2f(0.f, 0.f, 0.f));
  defender.seeBall(Vector2f(500.f, 0.f));
  defender.play();
  EXPECT_EQ(defender.card(), "BaselineDefenderCard/position");
}

TEST(BaselineDefender, IsTheDefenderByNumberOnlyWhilePlaying)
{
  BaselineRobot defender(2);
  defender.seeBall(Vector2f(-1000.f, 0.f));
  defender.gameInfo().state = STATE_READY;
  defender.play();
  EXPECT_EQ(defender.card(), "BaselinePositionForKickOffCard");

  BaselineRobot three(3);
  three.setPose(Pose2f(0.f, -3000.f, 0.f));
  three.seeBall(Vector2f(-2000.f, 0.f));
  three.addTeammate(4, Pose2f(0.f, -2100.f, 0.f));
  three.play();
  EXPECT_EQ(three.card(), "BaselineSupporterCard");
}
