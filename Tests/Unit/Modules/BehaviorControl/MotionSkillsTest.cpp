/**
 * @file MotionSkillsTest.cpp
 *
 * The skills that write the MotionRequest directly (Stand, the walks, WalkToBallAndKick, Dribble,
 * GetUpEngine, KeyframeMotion, PlayDead): the request they write and when they are done.
 */

#include "Unit/Modules/BehaviorControl/BehaviorTestBase.h"

class MotionSkillsTest : public BehaviorTestBase
{};

TEST_F(MotionSkillsTest, EveryCalledSkillIsImplemented)
{
  EXPECT_NO_THROW(skills.checkImplemented());
}

TEST_F(MotionSkillsTest, StandWritesStandAndIsDoneInStandPhase)
{
  auto& stand = skill<Skills::StandSkill>("Stand");
  frame(100, [&] { stand(); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::stand);
  EXPECT_FALSE(theMotionRequest.standHigh);
  EXPECT_FALSE(stand.isDone());
  frame(200, [&] { stand(/* high: */ true); });
  EXPECT_TRUE(theMotionRequest.standHigh);
  theMotionInfo.executedPhase = MotionPhase::stand;
  EXPECT_TRUE(stand.isDone());
}

TEST_F(MotionSkillsTest, WalkAtAbsoluteSpeedWritesSpeedInMillimetresPerSecond)
{
  auto& walk = skill<Skills::WalkAtAbsoluteSpeedSkill>("WalkAtAbsoluteSpeed");
  frame(100, [&] { walk(Pose2f(0.5f, 200.f, -50.f)); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkAtAbsoluteSpeed);
  expectPose(theMotionRequest.walkSpeed, Pose2f(0.5f, 200.f, -50.f));
  EXPECT_FALSE(walk.isDone());
  theMotionInfo.executedPhase = MotionPhase::walk;
  EXPECT_TRUE(walk.isDone());
}

TEST_F(MotionSkillsTest, WalkAtRelativeSpeedWritesRatios)
{
  auto& walk = skill<Skills::WalkAtRelativeSpeedSkill>("WalkAtRelativeSpeed");
  frame(100, [&] { walk(Pose2f(0.f, 0.8f, 0.f)); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkAtRelativeSpeed);
  expectPose(theMotionRequest.walkSpeed, Pose2f(0.f, 0.8f, 0.f));
  theMotionInfo.executedPhase = MotionPhase::walk;
  EXPECT_TRUE(walk.isDone());
}

TEST_F(MotionSkillsTest, WalkToPoseWritesRelativeTargetAndRecordsIt)
{
  auto& walk = skill<Skills::WalkToPoseSkill>("WalkToPose");
  MotionRequest::ObstacleAvoidance avoidance;
  avoidance.avoidance = Vector2f(0.f, 1.f);
  frame(100, [&] { walk(Pose2f(10_deg, 500.f, 100.f), Pose2f(0.5f, 0.5f, 0.4f), avoidance, true); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToPose);
  expectPose(theMotionRequest.walkTarget, Pose2f(10_deg, 500.f, 100.f));
  expectPose(theMotionRequest.walkSpeed, Pose2f(0.5f, 0.5f, 0.4f));
  EXPECT_TRUE(theMotionRequest.keepTargetRotation);
  EXPECT_EQ(theMotionRequest.obstacleAvoidance.avoidance, Vector2f(0.f, 1.f));
  EXPECT_EQ(theBehaviorStatus.walkingTo, Vector2f(500.f, 100.f));
  EXPECT_FLOAT_EQ(theBehaviorStatus.speed, 0.5f * 250.f);
  EXPECT_FALSE(walk.isDone());
  theMotionInfo.executedPhase = MotionPhase::walk;
  EXPECT_TRUE(walk.isDone());
}

TEST_F(MotionSkillsTest, WalkToBallAndKickWritesKickRequestAndIsDoneAfterAKick)
{
  auto& kick = skill<Skills::WalkToBallAndKickSkill>("WalkToBallAndKick");
  theMotionInfo.lastKickTimestamp = 50;
  const auto call = [&] { kick(20_deg, KickInfo::forwardFastRight, true, 0.7f, Pose2f(1.f, 0.9f, 0.8f), MotionRequest::ObstacleAvoidance(), false, false, Rangea(-5_deg, 5_deg)); };
  frame(100, call);
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToBallAndKick);
  EXPECT_NEAR(theMotionRequest.targetDirection, 20_deg, 1e-6f);
  EXPECT_EQ(theMotionRequest.kickType, KickInfo::forwardFastRight);
  EXPECT_TRUE(theMotionRequest.alignPrecisely);
  EXPECT_FLOAT_EQ(theMotionRequest.kickPower, 0.7f);
  expectPose(theMotionRequest.walkSpeed, Pose2f(1.f, 0.9f, 0.8f));
  EXPECT_FALSE(theMotionRequest.preStepAllowed);
  EXPECT_FALSE(theMotionRequest.turnKickAllowed);
  EXPECT_NEAR(theMotionRequest.directionPrecision.min, -5_deg, 1e-6f);
  EXPECT_NEAR(theMotionRequest.directionPrecision.max, 5_deg, 1e-6f);
  EXPECT_FALSE(kick.isDone());

  frame(200, call);
  EXPECT_FALSE(kick.isDone());
  theMotionInfo.lastKickTimestamp = 250;
  EXPECT_TRUE(kick.isDone());
}

TEST_F(MotionSkillsTest, WalkToBallAndKickDefaults)
{
  auto& kick = skill<Skills::WalkToBallAndKickSkill>("WalkToBallAndKick");
  frame(100, [&] { kick(0_deg, KickInfo::walkForwardsLeft, false, 1.f, Pose2f(1.f, 1.f, 1.f), MotionRequest::ObstacleAvoidance()); });
  EXPECT_TRUE(theMotionRequest.preStepAllowed);
  EXPECT_TRUE(theMotionRequest.turnKickAllowed);
  EXPECT_EQ(theMotionRequest.directionPrecision.min, 0.f);
  EXPECT_EQ(theMotionRequest.directionPrecision.max, 0.f);
}

TEST_F(MotionSkillsTest, DribbleWritesDribbleRequest)
{
  auto& dribble = skill<Skills::DribbleSkill>("Dribble");
  frame(100, [&] { dribble(-30_deg, Pose2f(0.5f, 1.f, 1.f), MotionRequest::ObstacleAvoidance(), true, 0.3f); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::dribble);
  EXPECT_NEAR(theMotionRequest.targetDirection, -30_deg, 1e-6f);
  expectPose(theMotionRequest.walkSpeed, Pose2f(0.5f, 1.f, 1.f));
  EXPECT_TRUE(theMotionRequest.alignPrecisely);
  EXPECT_FLOAT_EQ(theMotionRequest.kickPower, 0.3f);
  EXPECT_TRUE(theMotionRequest.preStepAllowed);
  EXPECT_TRUE(theMotionRequest.turnKickAllowed);
  theMotionInfo.executedPhase = MotionPhase::walk;
  EXPECT_TRUE(dribble.isDone());
}

TEST_F(MotionSkillsTest, GetUpEngineKeyframeMotionAndPlayDead)
{
  auto& getUp = skill<Skills::GetUpEngineSkill>("GetUpEngine");
  frame(100, [&] { getUp(); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::getUp);
  EXPECT_FALSE(getUp.isDone());
  theMotionInfo.executedPhase = MotionPhase::getUp;
  EXPECT_TRUE(getUp.isDone());

  auto& keyframe = skill<Skills::KeyframeMotionSkill>("KeyframeMotion");
  frame(200, [&] { keyframe(KeyframeMotionRequest::genuflectStand, true); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::keyframeMotion);
  EXPECT_EQ(theMotionRequest.keyframeMotionRequest.keyframeMotion, KeyframeMotionRequest::genuflectStand);
  EXPECT_TRUE(theMotionRequest.keyframeMotionRequest.mirror);
  theMotionInfo.executedPhase = MotionPhase::keyframeMotion;
  theMotionInfo.executedKeyframeMotion.keyframeMotion = KeyframeMotionRequest::genuflectStand;
  theMotionInfo.executedKeyframeMotion.mirror = false;
  EXPECT_FALSE(keyframe.isDone());
  theMotionInfo.executedKeyframeMotion.mirror = true;
  EXPECT_TRUE(keyframe.isDone());

  auto& playDead = skill<Skills::PlayDeadSkill>("PlayDead");
  frame(300, [&] { playDead(); });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::playDead);
  EXPECT_FALSE(playDead.isDone());
  theMotionInfo.executedPhase = MotionPhase::playDead;
  EXPECT_TRUE(playDead.isDone());
}
