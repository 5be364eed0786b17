/**
 * @file BaselineStrikerAndSupporterTest.cpp
 *
 * The baseline ball player and supporters, each run as a whole robot: when the striker shoots,
 * advances, passes, walks to the team ball, searches or waits for an opponent free kick, and
 * where the supporters stand.
 */

#include "Unit/Modules/BehaviorControl/BaselineTestSupport.h"
#include <gtest/gtest.h>

namespace
{
  const Vector2f opponentGoal(4500.f, 0.f);
}

TEST(BaselineStriker, ShootsAtTheGoalWithADosedForwardFastKickWhenClose)
{
  BaselineRobot striker(3);
  striker.setPose(Pose2f(0.f, 2000.f, 0.f));
  striker.seeBall(Vector2f(2500.f, 0.f));
  striker.play();
  EXPECT_EQ(striker.role().role, PlayerRole::ballPlayer);
  EXPECT_EQ(striker.card(), "BaselineStrikerCard/kickAtGoal");
  EXPECT_EQ(striker.behavior().activity, BehaviorStatus::striker);
  EXPECT_EQ(striker.motion().motion, MotionRequest::walkToBallAndKick);
  EXPECT_EQ(striker.motion().kickType, KickInfo::forwardFastLeft);
  EXPECT_NEAR(striker.motion().kickPower, 0.4f, 1e-4f); // 2 m to the goal + 1 m beyond it
  EXPECT_NEAR(striker.kickDirectionOnField(), 0.f, 1e-3f);
}

TEST(BaselineStriker, AdvancesWithAWalkKickFromFarAway)
{
  BaselineRobot striker(3);
  striker.setPose(Pose2f(0.f, -3000.f, 0.f));
  striker.seeBall(Vector2f(-2500.f, 500.f));
  striker.play();
  EXPECT_EQ(striker.card(), "BaselineStrikerCard/advance");
  EXPECT_EQ(striker.motion().kickType, KickInfo::walkForwardsLeft);
  EXPECT_NEAR(striker.kickDirectionOnField(), (opponentGoal - Vector2f(-2500.f, 500.f)).angle(), 1e-3f);
  EXPECT_EQ(striker.behavior().passTarget, -1);

  // Closer than 4.5 m: shoot; back beyond 4.8 m (hysteresis 300 mm): advance again.
  striker.seeBall(Vector2f(100.f, 0.f));
  striker.play();
  EXPECT_EQ(striker.card(), "BaselineStrikerCard/kickAtGoal");
  striker.seeBall(Vector2f(-200.f, 0.f));
  striker.play();
  EXPECT_EQ(striker.card(), "BaselineStrikerCard/kickAtGoal");
  striker.seeBall(Vector2f(-400.f, 0.f));
  striker.play();
  EXPECT_EQ(striker.card(), "BaselineStrikerCard/advance");
}

TEST(BaselineStriker, WalksToTheTeamBallOrSearchesWhenItLosesTheBall)
{
  BaselineRobot striker(3);
  striker.seeBall(Vector2f(1000.f, 0.f));
  striker.play();
  striker.loseBall();
  striker.play(95); // more than the 3 s timeout
  EXPECT_EQ(striker.card(), "BaselineStrikerCard/searchForBall");
  EXPECT_EQ(striker.motion().motion, MotionRequest::walkAtRelativeSpeed);
  EXPECT_NEAR(striker.motion().walkSpeed.rotation, 0.8f, 1e-5f);

  TeamBallModel& teamBall = striker.robot.get<TeamBallModel>("TeamBallModel");
  teamBall.isValid = true;
  teamBall.position = Vector2f(0.f, 1000.f);
  teamBall.timeWhenLastValid = striker.time + 33;
  striker.play();
  EXPECT_EQ(striker.card(), "BaselineStrikerCard/walkToTeamBall");
  EXPECT_EQ(striker.motion().motion, MotionRequest::walkToPose);
  EXPECT_NEAR(striker.walkTargetOnField().translation.y(), 1000.f, 1.f);

  striker.seeBall(Vector2f(1000.f, 0.f));
  striker.play(2);
  EXPECT_EQ(striker.motion().motion, MotionRequest::walkToBallAndKick);
}

TEST(BaselineStriker, KeepsItsDistanceDuringAnOpponentSetPlay)
{
  BaselineRobot striker(3);
  striker.setPose(Pose2f(0.f, -2000.f, 1000.f));
  striker.seeBall(Vector2f(1500.f, 0.f));
  striker.gameInfo().setPlay = SET_PLAY_KICK_IN;
  striker.gameInfo().kickingTeam = BaselineRobot::opponentTeam;
  striker.play();
  EXPECT_EQ(striker.card(), "BaselineStrikerCard/waitForFreeKick");
  EXPECT_EQ(striker.motion().motion, MotionRequest::walkToPose);
  // 1 m from the ball towards the own goal.
  EXPECT_NEAR(striker.walkTargetOnField().translation.x(), 500.f, 1.f);
  EXPECT_NEAR(striker.walkTargetOnField().translation.y(), 0.f, 1.f);

  // The own set play: go and kick.
  striker.gameInfo().kickingTeam = BaselineRobot::ownTeam;
  striker.play(2);
  EXPECT_EQ(striker.motion().motion, MotionRequest::walkToBallAndKick);
}

TEST(BaselineStriker, PassesToATeammateAheadInThePassingAttack)
{
  BaselineRobot striker(3, "PassingAttack");
  striker.setPose(Pose2f(0.f, -2000.f, 0.f));
  striker.seeBall(Vector2f(-1500.f, 0.f));
  striker.addTeammate(4, Pose2f(0.f, 0.f, 1500.f), /* seesBall: */ false);
  striker.play();
  EXPECT_EQ(striker.role().role, PlayerRole::ballPlayer);
  EXPECT_EQ(striker.card(), "BaselineStrikerCard/pass");
  EXPECT_EQ(striker.behavior().passTarget, 4);
  EXPECT_EQ(striker.motion().kickType, KickInfo::walkForwardsLeft);
  EXPECT_NEAR(striker.kickDirectionOnField(), 45_deg, 1e-3f);
  EXPECT_NEAR(striker.motion().walkSpeed.translation.x(), 0.9f, 1e-5f);

  // The teammate falls back behind the ball: no pass, advance towards the goal.
  striker.teammate(4).theRobotPose = Pose2f(0.f, -1600.f, 1500.f);
  striker.play();
  EXPECT_EQ(striker.card(), "BaselineStrikerCard/advance");
  EXPECT_EQ(striker.behavior().passTarget, -1);
}

TEST(BaselineSupporter, StandsInItsLaneBehindTheBall)
{
  BaselineRobot supporter(4);
  supporter.setPose(Pose2f(0.f, -2000.f, 1000.f));
  supporter.seeBall(Vector2f::Zero());
  supporter.addTeammate(2, Pose2f(0.f, -3000.f, 0.f), /* seesBall: */ false);
  supporter.addTeammate(3, Pose2f(0.f, -600.f, 0.f));
  supporter.play();
  EXPECT_EQ(supporter.role().role, PlayerRole::supporter1);
  EXPECT_EQ(supporter.card(), "BaselineSupporterCard");
  EXPECT_EQ(supporter.behavior().activity, BehaviorStatus::supporter);
  EXPECT_EQ(supporter.motion().motion, MotionRequest::walkToPose);
  Pose2f target = supporter.walkTargetOnField();
  EXPECT_NEAR(target.translation.x(), -1000.f, 1.f);
  EXPECT_NEAR(target.translation.y(), 1500.f, 1.f);
  EXPECT_NEAR(target.rotation, (-target.translation).angle(), 1e-3f);
  EXPECT_EQ(supporter.head().mode, HeadMotionRequest::targetOnGroundMode);

  // The ball near the left sideline: the lane is clipped to 300 mm inside the field.
  supporter.seeBall(Vector2f(1000.f, 2800.f));
  supporter.play();
  target = supporter.walkTargetOnField();
  EXPECT_NEAR(target.translation.x(), 0.f, 1.f);
  EXPECT_NEAR(target.translation.y(), 2700.f, 1.f);

  // Supporter 2 takes the other lane.
  BaselineRobot five(5);
  five.setPose(Pose2f(0.f, -2000.f, -1000.f));
  five.seeBall(Vector2f::Zero());
  five.addTeammate(2, Pose2f(0.f, -3000.f, 0.f), false);
  five.addTeammate(3, Pose2f(0.f, -600.f, 0.f));
  five.addTeammate(4, Pose2f(0.f, -2000.f, 1000.f));
  five.play();
  EXPECT_EQ(five.role().role, PlayerRole::supporter2);
  EXPECT_NEAR(five.walkTargetOnField().translation.y(), -1500.f, 1.f);
}
