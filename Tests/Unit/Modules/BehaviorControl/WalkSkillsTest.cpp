/**
 * @file WalkSkillsTest.cpp
 *
 * The walking skills built on WalkToPose (WalkToPoint, TurnAngle, TurnToPoint, WalkPotentialField,
 * WalkToKickoffPose): the walk request they lead to and when they are done.
 */

#include "Unit/Modules/BehaviorControl/BehaviorTestBase.h"

class WalkSkillsTest : public BehaviorTestBase
{};

TEST_F(WalkSkillsTest, WalkToPointWalksStraightToTheRelativeTarget)
{
  auto& walk = skill<Skills::WalkToPointSkill>("WalkToPoint");
  frame(100, [&] { walk(Pose2f(20_deg, 1000.f, -200.f), 0.6f); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToPose);
  expectPose(theMotionRequest.walkTarget, Pose2f(20_deg, 1000.f, -200.f));
  expectPose(theMotionRequest.walkSpeed, Pose2f(0.6f, 0.6f, 0.6f));
  EXPECT_FALSE(theMotionRequest.keepTargetRotation);
  EXPECT_TRUE(theMotionRequest.obstacleAvoidance.path.empty());
  EXPECT_EQ(theBehaviorStatus.walkingTo, Vector2f(1000.f, -200.f));
  EXPECT_FLOAT_EQ(theBehaviorStatus.speed, 0.6f * 250.f);
  EXPECT_FALSE(walk.isDone());

  frame(200, [&] { walk(Pose2f(0.f, 1000.f, 0.f), 1.f, false, false, /* disableAligning: */ true); });
  EXPECT_TRUE(theMotionRequest.keepTargetRotation);
}

TEST_F(WalkSkillsTest, WalkToPointIsDoneWithin15MillimetresAnd3Degrees)
{
  auto& walk = skill<Skills::WalkToPointSkill>("WalkToPoint");
  frame(100, [&] { walk(Pose2f(0.f, 16.f, 0.f)); });
  EXPECT_FALSE(walk.isDone());
  frame(200, [&] { walk(Pose2f(3.1_deg, 0.f, 0.f)); });
  EXPECT_FALSE(walk.isDone());
  frame(300, [&] { walk(Pose2f(2_deg, 10.f, 5.f)); });
  EXPECT_TRUE(walk.isDone());
  // Still walking (the walk has not stopped yet), then standing after a second.
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToPose);
  frame(800, [&] { walk(Pose2f(0.f, 50.f, 0.f)); });
  EXPECT_TRUE(walk.isDone());
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToPose);
  frame(1400, [&] { walk(Pose2f(0.f, 50.f, 0.f)); });
  EXPECT_TRUE(walk.isDone());
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::stand);
  EXPECT_FLOAT_EQ(theBehaviorStatus.speed, 0.f);
  // Pushed away: walk again.
  frame(1500, [&] { walk(Pose2f(0.f, 150.f, 0.f)); });
  EXPECT_FALSE(walk.isDone());
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToPose);
  frame(1600, [&] { walk(Pose2f(0.f, 0.f, 0.f)); });
  EXPECT_TRUE(walk.isDone());
  frame(1700, [&] { walk(Pose2f(11_deg, 0.f, 0.f)); });
  EXPECT_FALSE(walk.isDone());
}

TEST_F(WalkSkillsTest, WalkToPointStandsAtOnceIfTheWalkHasStopped)
{
  auto& walk = skill<Skills::WalkToPointSkill>("WalkToPoint");
  theMotionInfo.executedPhase = MotionPhase::stand;
  frame(100, [&] { walk(Pose2f(0.f, 5.f, 0.f)); });
  EXPECT_TRUE(walk.isDone());
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::stand);
}

TEST_F(WalkSkillsTest, WalkToPointWithDisableStandingKeepsWalking)
{
  auto& walk = skill<Skills::WalkToPointSkill>("WalkToPoint");
  theMotionInfo.executedPhase = MotionPhase::stand;
  frame(100, [&] { walk(Pose2f(0.f, 5.f, 0.f), 1.f, false, false, false, /* disableStanding: */ true); });
  EXPECT_TRUE(walk.isDone());
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToPose);
  frame(3000, [&] { walk(Pose2f(0.f, 5.f, 0.f), 1.f, false, false, false, true); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToPose);
}

TEST_F(WalkSkillsTest, TurnAngleTurnsRelativeToTheStartRotation)
{
  auto& turn = skill<Skills::TurnAngleSkill>("TurnAngle");
  theRobotPose = Pose2f(10_deg, 500.f, 500.f);
  frame(100, [&] { turn(90_deg); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToPose);
  expectPose(theMotionRequest.walkTarget, Pose2f(90_deg));
  EXPECT_FALSE(turn.isDone());

  theRobotPose = Pose2f(60_deg, 500.f, 500.f);
  frame(200, [&] { turn(90_deg); });
  expectPose(theMotionRequest.walkTarget, Pose2f(40_deg));
  EXPECT_FALSE(turn.isDone());

  theRobotPose = Pose2f(97_deg, 500.f, 500.f);
  frame(300, [&] { turn(90_deg); });
  expectPose(theMotionRequest.walkTarget, Pose2f(3_deg));
  EXPECT_TRUE(turn.isDone());
  frame(400, [&] { turn(90_deg, /* margin: */ 2_deg); });
  EXPECT_FALSE(turn.isDone());

  // Not called in a frame: the next call starts a new turn.
  frame(500, [] {});
  frame(600, [&] { turn(-90_deg); });
  expectPose(theMotionRequest.walkTarget, Pose2f(-90_deg));
}

TEST_F(WalkSkillsTest, TurnToPointTurnsToTheDirectionOfThePointAtTheStart)
{
  auto& turn = skill<Skills::TurnToPointSkill>("TurnToPoint");
  theRobotPose = Pose2f(30_deg, 0.f, 0.f);
  frame(100, [&] { turn(Vector2f(0.f, 1000.f)); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToPose);
  expectPose(theMotionRequest.walkTarget, Pose2f(90_deg));
  EXPECT_FALSE(turn.isDone());

  theRobotPose = Pose2f(116_deg, 0.f, 0.f);
  frame(200, [&] { turn(Vector2f(0.f, 1000.f)); });
  EXPECT_TRUE(turn.isDone());
  frame(300, [&] { turn(Vector2f(0.f, 1000.f), /* margin: */ 3_deg); });
  EXPECT_FALSE(turn.isDone());
}

TEST_F(WalkSkillsTest, WalkPotentialFieldWalksTowardsTheFieldTarget)
{
  auto& walk = skill<Skills::WalkPotentialFieldSkill>("WalkPotentialField");
  theRobotPose = Pose2f(0.f, -1000.f, 0.f);
  seeBall(Vector2f(0.f, 1000.f));

  frame(100, [&] { walk(Vector2f(2000.f, 0.f), -1, /* straight: */ true); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToPose);
  expectPose(theMotionRequest.walkTarget, Pose2f(0.f, 200.f, 0.f));

  // Not straight: the walk vector is short, so the robot turns to the ball.
  frame(200, [&] { walk(Vector2f(2000.f, 0.f), -1); });
  expectPose(theMotionRequest.walkTarget, Pose2f(90_deg, 200.f, 0.f));
  EXPECT_TRUE(theMotionRequest.keepTargetRotation);
  frame(300, [&] { walk(Vector2f(2000.f, 0.f), -1, false, 0.5f, /* useRotation: */ true, /* rotation: */ 0.3f); });
  expectPose(theMotionRequest.walkTarget, Pose2f(0.3f, 200.f, 0.f));

  // Near the target the attraction shrinks.
  frame(400, [&] { walk(Vector2f(-750.f, 0.f), -1, true); });
  expectPose(theMotionRequest.walkTarget, Pose2f(0.f, 100.f, 0.f));

  // The field is computed on the field and walked relative to the robot.
  theRobotPose = Pose2f(90_deg, -1000.f, 0.f);
  frame(500, [&] { walk(Vector2f(2000.f, 0.f), -1, true); });
  EXPECT_NEAR(theMotionRequest.walkTarget.translation.x(), 0.f, 1e-3f);
  EXPECT_NEAR(theMotionRequest.walkTarget.translation.y(), -200.f, 1e-3f);
}

TEST_F(WalkSkillsTest, WalkPotentialFieldKeepsAwayFromTeammates)
{
  auto& walk = skill<Skills::WalkPotentialFieldSkill>("WalkPotentialField");
  theRobotPose = Pose2f(0.f, 0.f, 0.f);
  Teammate mate;
  mate.number = 2;
  mate.status = Teammate::PLAYING;
  mate.theRobotPose = Pose2f(0.f, 0.f, 300.f);
  theTeamData.teammates.push_back(mate);
  frame(100, [&] { walk(Vector2f(3000.f, 0.f), -1, true); });
  EXPECT_NEAR(theMotionRequest.walkTarget.translation.x(), 200.f, 1e-2f);
  EXPECT_NEAR(theMotionRequest.walkTarget.translation.y(), -(350.f - 300.f * 350.f / 800.f), 1e-2f);

  // Penalized teammates and the goalkeeper do not repel.
  theTeamData.teammates[0].status = Teammate::PENALIZED;
  frame(200, [&] { walk(Vector2f(3000.f, 0.f), -1, true); });
  EXPECT_NEAR(theMotionRequest.walkTarget.translation.y(), 0.f, 1e-3f);
}

TEST_F(WalkSkillsTest, WalkToKickoffPoseWalksThereAndStands)
{
  auto& walk = skill<Skills::WalkToKickoffPoseSkill>("WalkToKickoffPose");
  const Pose2f kickoffPose(0.f, -3000.f, 0.f);
  theRobotPose = Pose2f(0.f, -1000.f, 0.f);
  frame(100, [&] { walk(kickoffPose); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToPose);
  expectPose(theMotionRequest.walkTarget, Pose2f(0.f, -2000.f, 0.f));
  expectPose(theMotionRequest.walkSpeed, Pose2f(1.f, 1.f, 1.f));
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::panTiltMode); // looking around, not at the ball
  EXPECT_FALSE(walk.isDone());

  theRobotPose = Pose2f(0.f, -2900.f, 0.f);
  frame(200, [&] { walk(kickoffPose); });
  frame(300, [&] { walk(kickoffPose); });
  expectPose(theMotionRequest.walkSpeed, Pose2f(0.7f, 0.7f, 0.7f));

  theRobotPose = Pose2f(2_deg, -2980.f, 0.f);
  frame(1250, [&] { walk(kickoffPose); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::stand);
  EXPECT_FALSE(theMotionRequest.standHigh);
  EXPECT_TRUE(walk.isDone());

  theMotionInfo.executedPhase = MotionPhase::stand;
  frame(2300, [&] { walk(kickoffPose); });
  EXPECT_TRUE(theMotionRequest.standHigh);

  // Pushed away: walk back.
  theRobotPose = Pose2f(0.f, -2500.f, 0.f);
  frame(2400, [&] { walk(kickoffPose); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToPose);
  EXPECT_FALSE(walk.isDone());
}
