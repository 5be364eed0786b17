/**
 * @file BallSkillsTest.cpp
 *
 * The skills that play the ball (GoToBallAndKick, GoToBallAndDribble, InterceptBall,
 * AfterInterceptBall): the motion and head requests they write and when they are done.
 */

#include "Unit/Modules/BehaviorControl/BehaviorTestBase.h"
#include <limits>

class BallSkillsTest : public BehaviorTestBase
{
protected:
  /** A ball rolls towards the robot and will cross its y axis at y in a second. */
  void ballComing(float y)
  {
    seeBall(Vector2f(1500.f, y));
    theFieldBall.intersectionPositionWithOwnYAxis = Vector2f(0.f, y);
    theFieldBall.timeUntilIntersectsOwnYAxis = 1.f;
  }

  void ballStopped()
  {
    theFieldBall.intersectionPositionWithOwnYAxis = Vector2f::Zero();
    theFieldBall.timeUntilIntersectsOwnYAxis = std::numeric_limits<float>::max();
  }
};

TEST_F(BallSkillsTest, GoToBallAndKickWritesWalkToBallAndKick)
{
  auto& kick = skill<Skills::GoToBallAndKickSkill>("GoToBallAndKick");
  seeBall(Vector2f(1000.f, 200.f));
  frame(1000, [&] { kick(30_deg, KickInfo::walkForwardsLeft); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToBallAndKick);
  EXPECT_NEAR(theMotionRequest.targetDirection, 30_deg, 1e-6f);
  EXPECT_EQ(theMotionRequest.kickType, KickInfo::walkForwardsLeft);
  EXPECT_TRUE(theMotionRequest.alignPrecisely);
  EXPECT_FLOAT_EQ(theMotionRequest.kickPower, 1.f);
  expectPose(theMotionRequest.walkSpeed, Pose2f(1.f, 1.f, 1.f));
  EXPECT_TRUE(theMotionRequest.preStepAllowed);
  EXPECT_TRUE(theMotionRequest.turnKickAllowed);
  EXPECT_EQ(theMotionRequest.directionPrecision.min, 0.f);
  EXPECT_EQ(theMotionRequest.directionPrecision.max, 0.f);
  EXPECT_TRUE(theMotionRequest.obstacleAvoidance.path.empty());
  EXPECT_EQ(theBehaviorStatus.walkingTo, Vector2f(1000.f, 200.f));
  // Far from the ball, the head looks around keeping the ball in view: here at the ball.
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::targetOnGroundMode);
  EXPECT_EQ(theHeadMotionRequest.target, Vector3f(1000.f, 200.f, 50.f));

  frame(1100, [&] { kick(-10_deg, KickInfo::forwardFastRight, false, 3500.f, false, false, Pose2f(0.5f, 0.6f, 0.7f), Rangea(-3_deg, 4_deg)); });
  EXPECT_NEAR(theMotionRequest.targetDirection, -10_deg, 1e-6f);
  EXPECT_EQ(theMotionRequest.kickType, KickInfo::forwardFastRight);
  EXPECT_FALSE(theMotionRequest.alignPrecisely);
  EXPECT_FLOAT_EQ(theMotionRequest.kickPower, 0.5f);
  EXPECT_FALSE(theMotionRequest.preStepAllowed);
  EXPECT_FALSE(theMotionRequest.turnKickAllowed);
  expectPose(theMotionRequest.walkSpeed, Pose2f(0.5f, 0.6f, 0.7f));
  EXPECT_NEAR(theMotionRequest.directionPrecision.min, -3_deg, 1e-6f);
  EXPECT_NEAR(theMotionRequest.directionPrecision.max, 4_deg, 1e-6f);
}

TEST_F(BallSkillsTest, GoToBallAndKickIsDoneAfterAKickThatEndedSinceItStarted)
{
  auto& kick = skill<Skills::GoToBallAndKickSkill>("GoToBallAndKick");
  seeBall(Vector2f(300.f, 0.f));
  theMotionInfo.lastKickTimestamp = 500; // a kick before the skill started
  frame(1000, [&] { kick(0_deg, KickInfo::walkForwardsLeft); });
  EXPECT_FALSE(kick.isDone());
  frame(1100, [&] { kick(0_deg, KickInfo::walkForwardsLeft); });
  EXPECT_FALSE(kick.isDone());

  theMotionInfo.lastKickTimestamp = 1150;
  EXPECT_TRUE(kick.isDone());
  frame(1200, [&] { kick(0_deg, KickInfo::walkForwardsLeft); });
  EXPECT_TRUE(kick.isDone());
  // The next execution starts over.
  frame(1300, [&] { kick(0_deg, KickInfo::walkForwardsLeft); });
  EXPECT_FALSE(kick.isDone());
  theMotionInfo.lastKickTimestamp = 1350;
  EXPECT_TRUE(kick.isDone());
}

TEST_F(BallSkillsTest, GoToBallAndKickDosesForwardFastKicksByLength)
{
  auto& kick = skill<Skills::GoToBallAndKickSkill>("GoToBallAndKick");
  seeBall(Vector2f(1000.f, 0.f));
  frame(100, [&] { kick(0_deg, KickInfo::forwardFastLeft, true, 500.f); });
  EXPECT_FLOAT_EQ(theMotionRequest.kickPower, 0.f);
  frame(200, [&] { kick(0_deg, KickInfo::forwardFastLeft, true, 7000.f); });
  EXPECT_FLOAT_EQ(theMotionRequest.kickPower, 1.f);
  frame(300, [&] { kick(0_deg, KickInfo::forwardFastLeft); });
  EXPECT_FLOAT_EQ(theMotionRequest.kickPower, 1.f);
}

TEST_F(BallSkillsTest, GoToBallAndKickLooksAtTheBallWhenClose)
{
  auto& kick = skill<Skills::GoToBallAndKickSkill>("GoToBallAndKick");
  seeBall(Vector2f(200.f, 50.f));
  theBallModel.estimate.position = Vector2f(190.f, 40.f);
  frame(100, [&] { kick(0_deg, KickInfo::walkForwardsLeft); });
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::targetOnGroundMode);
  EXPECT_EQ(theHeadMotionRequest.target, Vector3f(190.f, 40.f, 50.f));
}

TEST_F(BallSkillsTest, GoToBallAndDribbleWritesDribble)
{
  auto& dribble = skill<Skills::GoToBallAndDribbleSkill>("GoToBallAndDribble");
  seeBall(Vector2f(800.f, -100.f));
  frame(100, [&] { dribble(-20_deg); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::dribble);
  EXPECT_NEAR(theMotionRequest.targetDirection, -20_deg, 1e-6f);
  expectPose(theMotionRequest.walkSpeed, Pose2f(1.f, 1.f, 1.f));
  EXPECT_FALSE(theMotionRequest.alignPrecisely);
  EXPECT_FLOAT_EQ(theMotionRequest.kickPower, 1.f);
  EXPECT_EQ(theBehaviorStatus.walkingTo, Vector2f(800.f, -100.f));
  frame(200, [&] { dribble(0_deg, true, 0.4f, false, false); });
  EXPECT_TRUE(theMotionRequest.alignPrecisely);
  EXPECT_FLOAT_EQ(theMotionRequest.kickPower, 0.4f);
  EXPECT_FALSE(theMotionRequest.preStepAllowed);
  EXPECT_FALSE(theMotionRequest.turnKickAllowed);
}

TEST_F(BallSkillsTest, InterceptBallStandsOrWalksSidewaysOntoTheBallLine)
{
  auto& intercept = skill<Skills::InterceptBallSkill>("InterceptBall");
  const unsigned methods = bit(Interception::stand) | bit(Interception::walk);
  ballComing(30.f);
  frame(100, [&] { intercept(methods); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::stand);
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::targetOnGroundMode);
  EXPECT_FALSE(intercept.isDone());

  ballComing(400.f);
  frame(200, [&] { intercept(methods); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToPose);
  expectPose(theMotionRequest.walkTarget, Pose2f(0.f, 0.f, 400.f));
  EXPECT_TRUE(theMotionRequest.keepTargetRotation);
  EXPECT_FALSE(intercept.isDone());

  ballComing(-250.f);
  frame(300, [&] { intercept(methods); });
  expectPose(theMotionRequest.walkTarget, Pose2f(0.f, 0.f, -250.f));

  ballStopped();
  frame(400, [&] { intercept(methods); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::stand);
  EXPECT_TRUE(intercept.isDone());
}

TEST_F(BallSkillsTest, InterceptBallUsesANarrowMethodIfNoWiderOneIsAllowed)
{
  auto& intercept = skill<Skills::InterceptBallSkill>("InterceptBall");
  ballComing(400.f);
  frame(100, [&] { intercept(bit(Interception::stand)); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::stand);
}

TEST_F(BallSkillsTest, InterceptBallGenuflectsToTheSideOfTheBallAndGetsUp)
{
  auto& intercept = skill<Skills::InterceptBallSkill>("InterceptBall");
  const unsigned methods = bit(Interception::stand) | bit(Interception::genuflectStandDefender) | bit(Interception::walk);
  ballComing(200.f);
  frame(100, [&] { intercept(methods); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::keyframeMotion);
  EXPECT_EQ(theMotionRequest.keyframeMotionRequest.keyframeMotion, KeyframeMotionRequest::genuflectStandDefender);
  EXPECT_FALSE(theMotionRequest.keyframeMotionRequest.mirror);

  // Down for two seconds, then up once the ball does not come any more.
  ballStopped();
  frame(1500, [&] { intercept(methods); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::keyframeMotion);
  frame(2200, [&] { intercept(methods); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::getUp);
  EXPECT_FALSE(intercept.isDone());
  theMotionInfo.executedPhase = MotionPhase::getUp;
  frame(2300, [&] { intercept(methods); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::stand);
  EXPECT_TRUE(intercept.isDone());
}

TEST_F(BallSkillsTest, InterceptBallMirrorsToTheRightAndCanJump)
{
  auto& intercept = skill<Skills::InterceptBallSkill>("InterceptBall");
  ballComing(-200.f);
  frame(100, [&] { intercept(bit(Interception::genuflectStand) | bit(Interception::walk)); });
  EXPECT_EQ(theMotionRequest.keyframeMotionRequest.keyframeMotion, KeyframeMotionRequest::genuflectStand);
  EXPECT_TRUE(theMotionRequest.keyframeMotionRequest.mirror);

  frame(200, [] {});
  ballComing(-300.f);
  frame(300, [&] { intercept(bit(Interception::jumpLeft) | bit(Interception::jumpRight)); });
  EXPECT_EQ(theMotionRequest.keyframeMotionRequest.keyframeMotion, KeyframeMotionRequest::keeperJumpLeft);
  EXPECT_TRUE(theMotionRequest.keyframeMotionRequest.mirror);

  frame(400, [] {});
  ballComing(300.f);
  frame(500, [&] { intercept(bit(Interception::jumpLeft) | bit(Interception::jumpRight)); });
  EXPECT_EQ(theMotionRequest.keyframeMotionRequest.keyframeMotion, KeyframeMotionRequest::keeperJumpLeft);
  EXPECT_FALSE(theMotionRequest.keyframeMotionRequest.mirror);
}

TEST_F(BallSkillsTest, InterceptBallWithoutDivingOnlyAnnounces)
{
  auto& intercept = skill<Skills::InterceptBallSkill>("InterceptBall");
  const unsigned methods = bit(Interception::genuflectStand) | bit(Interception::walk);
  ballComing(150.f);
  frame(100, [&] { intercept(methods, true, /* allowDive: */ false); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::stand);
  frame(200, [&] { intercept(methods, true, false); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::stand);
  EXPECT_TRUE(intercept.isDone());
}

TEST_F(BallSkillsTest, AfterInterceptBallContinuesTheDiveAndGetsUp)
{
  auto& after = skill<Skills::AfterInterceptBallSkill>("AfterInterceptBall");
  theMotionRequest.motion = MotionRequest::keyframeMotion;
  theMotionRequest.keyframeMotionRequest.keyframeMotion = KeyframeMotionRequest::genuflectStand;
  theMotionRequest.keyframeMotionRequest.mirror = true;
  ballStopped();
  frame(100, [&] { after(); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::keyframeMotion);
  EXPECT_EQ(theMotionRequest.keyframeMotionRequest.keyframeMotion, KeyframeMotionRequest::genuflectStand);
  EXPECT_TRUE(theMotionRequest.keyframeMotionRequest.mirror);
  frame(2200, [&] { after(); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::getUp);
  EXPECT_FALSE(after.isDone());
  theMotionInfo.executedPhase = MotionPhase::getUp;
  frame(2300, [&] { after(); });
  EXPECT_TRUE(after.isDone());
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::getUp);

  // Without getting up, it never ends.
  frame(2400, [] {});
  theMotionInfo.executedPhase = MotionPhase::keyframeMotion;
  theMotionRequest.motion = MotionRequest::keyframeMotion;
  theMotionRequest.keyframeMotionRequest.keyframeMotion = KeyframeMotionRequest::keeperJumpLeft;
  frame(2500, [&] { after(false); });
  frame(6000, [&] { after(false); });
  EXPECT_EQ(theMotionRequest.keyframeMotionRequest.keyframeMotion, KeyframeMotionRequest::keeperJumpLeft);
  EXPECT_FALSE(after.isDone());
}
