/**
 * @file OutputSkillsTest.cpp
 *
 * The skills that write the BehaviorStatus or the ArmMotionRequest (Activity, PassTarget,
 * RecordTargetAndSpeed, KeyFrameArms, KeyFrameSingleArm, ArmObstacleAvoidance, ArmContact) and
 * those that have no output in this host (Say, PlaySound, Annotation, CountDownHalfTime,
 * TeamCountdown).
 */

#include "Unit/Modules/BehaviorControl/BehaviorTestBase.h"

class OutputSkillsTest : public BehaviorTestBase
{};

TEST_F(OutputSkillsTest, ActivityPassTargetAndRecordTargetAndSpeed)
{
  frame(100, [&] { skill<Skills::ActivitySkill>("Activity")(BehaviorStatus::mcsdaDefender); });
  EXPECT_EQ(theBehaviorStatus.activity, BehaviorStatus::mcsdaDefender);

  frame(200, [&] { skill<Skills::PassTargetSkill>("PassTarget")(4, Vector2f(1000.f, 500.f)); });
  EXPECT_EQ(theBehaviorStatus.passTarget, 4);
  EXPECT_EQ(theBehaviorStatus.shootingTo, Vector2f(1000.f, 500.f));
  frame(300, [&] { skill<Skills::PassTargetSkill>("PassTarget")(-1); });
  EXPECT_EQ(theBehaviorStatus.passTarget, -1);
  EXPECT_EQ(theBehaviorStatus.shootingTo, Vector2f::Zero());

  frame(400, [&] { skill<Skills::RecordTargetAndSpeedSkill>("RecordTargetAndSpeed")(Vector2f(300.f, -20.f), 0.4f); });
  EXPECT_EQ(theBehaviorStatus.walkingTo, Vector2f(300.f, -20.f));
  EXPECT_FLOAT_EQ(theBehaviorStatus.speed, 100.f);
}

TEST_F(OutputSkillsTest, KeyFrameArmsAndSingleArm)
{
  frame(100, [&] { skill<Skills::KeyFrameArmsSkill>("KeyFrameArms")(ArmKeyFrameRequest::keeperStand, true); });
  for(Arms::Arm arm : {Arms::left, Arms::right})
  {
    EXPECT_EQ(theArmMotionRequest.armMotion[arm], ArmMotionRequest::keyFrame);
    EXPECT_EQ(theArmMotionRequest.armKeyFrameRequest.arms[arm].motion, ArmKeyFrameRequest::keeperStand);
    EXPECT_TRUE(theArmMotionRequest.armKeyFrameRequest.arms[arm].fast);
  }
  frame(200, [&] { skill<Skills::KeyFrameSingleArmSkill>("KeyFrameSingleArm")(ArmKeyFrameRequest::back, Arms::right); });
  EXPECT_EQ(theArmMotionRequest.armMotion[Arms::left], ArmMotionRequest::none);
  EXPECT_EQ(theArmMotionRequest.armMotion[Arms::right], ArmMotionRequest::keyFrame);
  EXPECT_EQ(theArmMotionRequest.armKeyFrameRequest.arms[Arms::right].motion, ArmKeyFrameRequest::back);
  EXPECT_FALSE(theArmMotionRequest.armKeyFrameRequest.arms[Arms::right].fast);
}

TEST_F(OutputSkillsTest, ArmObstacleAvoidanceTakesTheArmOnTheObstacleSideBack)
{
  auto& avoid = skill<Skills::ArmObstacleAvoidanceSkill>("ArmObstacleAvoidance");
  theMotionRequest.motion = MotionRequest::walkToPose;
  theMotionInfo.executedPhase = MotionPhase::walk;
  Obstacle obstacle;
  obstacle.center = Vector2f(200.f, 200.f);
  obstacle.left = Vector2f(150.f, 250.f);
  obstacle.right = Vector2f(250.f, 150.f);
  theObstacleModel.obstacles.push_back(obstacle);

  // Right after it started, the arms stay in front for the dead time (500 ms).
  frame(1000, [&] { avoid(); });
  EXPECT_EQ(theArmMotionRequest.armMotion[Arms::left], ArmMotionRequest::none);
  frame(1600, [&] { avoid(); });
  EXPECT_EQ(theArmMotionRequest.armMotion[Arms::left], ArmMotionRequest::keyFrame);
  EXPECT_EQ(theArmMotionRequest.armKeyFrameRequest.arms[Arms::left].motion, ArmKeyFrameRequest::back);
  EXPECT_EQ(theArmMotionRequest.armMotion[Arms::right], ArmMotionRequest::none);

  // The arm stays back for a second after the obstacle is gone.
  theObstacleModel.obstacles.clear();
  frame(2400, [&] { avoid(); });
  EXPECT_EQ(theArmMotionRequest.armMotion[Arms::left], ArmMotionRequest::keyFrame);
  frame(2700, [&] { avoid(); });
  EXPECT_EQ(theArmMotionRequest.armMotion[Arms::left], ArmMotionRequest::none);

  // Obstacles on the right, but too far away.
  obstacle.center = obstacle.left = obstacle.right = Vector2f(300.f, -400.f);
  theObstacleModel.obstacles.push_back(obstacle);
  frame(4000, [&] { avoid(); });
  EXPECT_EQ(theArmMotionRequest.armMotion[Arms::right], ArmMotionRequest::none);
  theObstacleModel.obstacles[0].center = theObstacleModel.obstacles[0].left = theObstacleModel.obstacles[0].right = Vector2f(100.f, -300.f);
  frame(4100, [&] { skill<Skills::ArmObstacleAvoidanceSingleArmSkill>("ArmObstacleAvoidanceSingleArm")(Arms::right); });
  frame(4700, [&] { skill<Skills::ArmObstacleAvoidanceSingleArmSkill>("ArmObstacleAvoidanceSingleArm")(Arms::right); });
  EXPECT_EQ(theArmMotionRequest.armMotion[Arms::right], ArmMotionRequest::keyFrame);
  EXPECT_EQ(theArmMotionRequest.armMotion[Arms::left], ArmMotionRequest::none);
}

TEST_F(OutputSkillsTest, ArmObstacleAvoidanceKeepsTheArmsInFrontWhenNotWalking)
{
  auto& avoid = skill<Skills::ArmObstacleAvoidanceSkill>("ArmObstacleAvoidance");
  theMotionRequest.motion = MotionRequest::stand;
  theMotionInfo.executedPhase = MotionPhase::stand;
  Obstacle obstacle;
  obstacle.center = obstacle.left = obstacle.right = Vector2f(100.f, 200.f);
  theObstacleModel.obstacles.push_back(obstacle);
  frame(1000, [&] { avoid(); });
  frame(2000, [&] { avoid(); });
  EXPECT_EQ(theArmMotionRequest.armMotion[Arms::left], ArmMotionRequest::none);
}

TEST_F(OutputSkillsTest, SkillsWithoutOutputChangeNoRequest)
{
  theMotionRequest.motion = MotionRequest::walkToPose;
  theHeadMotionRequest.pan = 0.3f;
  theBehaviorStatus.activity = BehaviorStatus::striker;
  theGameInfo.secsRemaining = 10;
  frame(100, [&] {
    skill<Skills::ArmContactSkill>("ArmContact")();
    skill<Skills::ArmContactSingleArmSkill>("ArmContactSingleArm")(Arms::left);
    skill<Skills::SaySkill>("Say")("hello");
    skill<Skills::PlaySoundSkill>("PlaySound")("lost.wav");
    skill<Skills::AnnotationSkill>("Annotation")("note");
    skill<Skills::CountDownHalfTimeSkill>("CountDownHalfTime")();
    skill<Skills::TeamCountdownSkill>("TeamCountdown")(1000);
  });
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToPose);
  EXPECT_FLOAT_EQ(theHeadMotionRequest.pan, 0.3f);
  EXPECT_EQ(theBehaviorStatus.activity, BehaviorStatus::striker);
  EXPECT_EQ(theArmMotionRequest.armMotion[Arms::left], ArmMotionRequest::none);
  EXPECT_EQ(theArmMotionRequest.armMotion[Arms::right], ArmMotionRequest::none);
}

TEST_F(OutputSkillsTest, UnimplementedSkillsFailAtStartUp)
{
  skill<Skills::PanAndTiltGridSkill>("PanAndTiltGrid");
  EXPECT_THROW(skills.checkImplemented(), std::runtime_error);
}
