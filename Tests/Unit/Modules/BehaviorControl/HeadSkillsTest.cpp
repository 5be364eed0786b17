/**
 * @file HeadSkillsTest.cpp
 *
 * The skills that move the head (LookForward, LookAtAngles, LookAtPoint, LookAtBall,
 * LookAtGlobalBall, LookLeftAndRight, LookActive, GoToBallHeadControl): the HeadMotionRequest
 * they write.
 */

#include "Unit/Modules/BehaviorControl/BehaviorTestBase.h"

class HeadSkillsTest : public BehaviorTestBase
{};

TEST_F(HeadSkillsTest, LookForward)
{
  frame(100, [&] { skill<Skills::LookForwardSkill>("LookForward")(); });
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::panTiltMode);
  EXPECT_EQ(theHeadMotionRequest.cameraControlMode, HeadMotionRequest::autoCamera);
  EXPECT_FLOAT_EQ(theHeadMotionRequest.pan, 0.f);
  EXPECT_FLOAT_EQ(theHeadMotionRequest.tilt, 0.38f);
  EXPECT_NEAR(theHeadMotionRequest.speed, 150_deg, 1e-5f);
  EXPECT_FALSE(theHeadMotionRequest.stopAndGoMode);
}

TEST_F(HeadSkillsTest, LookAtAngles)
{
  auto& look = skill<Skills::LookAtAnglesSkill>("LookAtAngles");
  frame(100, [&] { look(0.5f, -0.2f); });
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::panTiltMode);
  EXPECT_EQ(theHeadMotionRequest.cameraControlMode, HeadMotionRequest::autoCamera);
  EXPECT_FLOAT_EQ(theHeadMotionRequest.pan, 0.5f);
  EXPECT_FLOAT_EQ(theHeadMotionRequest.tilt, -0.2f);
  EXPECT_NEAR(theHeadMotionRequest.speed, 180_deg, 1e-5f);
  frame(200, [&] { look(0.1f, 0.2f, 1.f, HeadMotionRequest::upperCamera, /* calibrationMode: */ true); });
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::calibrationMode);
  EXPECT_EQ(theHeadMotionRequest.cameraControlMode, HeadMotionRequest::upperCamera);
  EXPECT_FLOAT_EQ(theHeadMotionRequest.speed, 1.f);
}

TEST_F(HeadSkillsTest, LookAtPoint)
{
  auto& look = skill<Skills::LookAtPointSkill>("LookAtPoint");
  frame(100, [&] { look(Vector3f(1000.f, -300.f, 0.f)); });
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::targetOnGroundMode);
  EXPECT_EQ(theHeadMotionRequest.cameraControlMode, HeadMotionRequest::autoCamera);
  EXPECT_EQ(theHeadMotionRequest.target, Vector3f(1000.f, -300.f, 0.f));
  EXPECT_NEAR(theHeadMotionRequest.speed, 180_deg, 1e-5f);
  frame(200, [&] { look(Vector3f(500.f, 0.f, 50.f), HeadMotionRequest::lowerCamera, 90_deg); });
  EXPECT_EQ(theHeadMotionRequest.cameraControlMode, HeadMotionRequest::lowerCamera);
  EXPECT_NEAR(theHeadMotionRequest.speed, 90_deg, 1e-5f);
}

TEST_F(HeadSkillsTest, LookAtBallUsesTheOwnBallThenTheTeamBall)
{
  auto& look = skill<Skills::LookAtBallSkill>("LookAtBall");
  theRobotPose = Pose2f(0.f, -1000.f, 0.f);
  seeBall(Vector2f(600.f, 100.f));
  frame(100, [&] { look(); });
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::targetOnGroundMode);
  EXPECT_EQ(theHeadMotionRequest.target, Vector3f(600.f, 100.f, 50.f));
  EXPECT_NEAR(theHeadMotionRequest.speed, 180_deg, 1e-5f);

  // Mirrored about the field center: the ball at (-400, 100) on the field becomes (400, -100).
  frame(200, [&] { look(/* mirrored: */ true); });
  EXPECT_NEAR(theHeadMotionRequest.target.x(), 1400.f, 1e-2f);
  EXPECT_NEAR(theHeadMotionRequest.target.y(), -100.f, 1e-2f);

  loseBall(3000);
  theTeamBallModel.isValid = true;
  theTeamBallModel.position = Vector2f(0.f, 500.f);
  frame(300, [&] { look(); });
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::targetOnGroundMode);
  EXPECT_NEAR(theHeadMotionRequest.target.x(), 1000.f, 1e-2f);
  EXPECT_NEAR(theHeadMotionRequest.target.y(), 500.f, 1e-2f);

  // forceOwnEstimate ignores the team ball.
  frame(400, [&] { look(false, /* forceOwnEstimate: */ true); });
  EXPECT_EQ(theHeadMotionRequest.target, Vector3f(600.f, 100.f, 50.f));

  // No ball at all: look around.
  theTeamBallModel.isValid = false;
  frame(500, [&] { look(); });
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::panTiltMode);
}

TEST_F(HeadSkillsTest, LookAtGlobalBall)
{
  auto& look = skill<Skills::LookAtGlobalBallSkill>("LookAtGlobalBall");
  theRobotPose = Pose2f(90_deg, 0.f, 0.f);
  theTeamBallModel.isValid = true;
  theTeamBallModel.position = Vector2f(0.f, 800.f);
  frame(100, [&] { look(); });
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::targetOnGroundMode);
  EXPECT_NEAR(theHeadMotionRequest.target.x(), 800.f, 1e-2f);
  EXPECT_NEAR(theHeadMotionRequest.target.y(), 0.f, 1e-2f);
  EXPECT_FLOAT_EQ(theHeadMotionRequest.target.z(), 50.f);
  frame(200, [&] { look(/* mirrored: */ true); });
  EXPECT_NEAR(theHeadMotionRequest.target.x(), -800.f, 1e-2f);
}

TEST_F(HeadSkillsTest, LookLeftAndRightTurnsAtTheSides)
{
  auto& look = skill<Skills::LookLeftAndRightSkill>("LookLeftAndRight");
  frame(1000, [&] { look(); });
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::panTiltMode);
  EXPECT_NEAR(theHeadMotionRequest.pan, 50_deg, 1e-5f);
  EXPECT_NEAR(theHeadMotionRequest.tilt, 23_deg, 1e-5f);
  EXPECT_NEAR(theHeadMotionRequest.speed, 100_deg, 1e-5f);
  // At 100 deg/s, the head needs half a second to reach 50 degrees.
  frame(1300, [&] { look(); });
  EXPECT_NEAR(theHeadMotionRequest.pan, 50_deg, 1e-5f);
  frame(1500, [&] { look(); });
  EXPECT_NEAR(theHeadMotionRequest.pan, -50_deg, 1e-5f);
  frame(2400, [&] { look(); });
  EXPECT_NEAR(theHeadMotionRequest.pan, -50_deg, 1e-5f);
  frame(2500, [&] { look(); });
  EXPECT_NEAR(theHeadMotionRequest.pan, 50_deg, 1e-5f);

  frame(2600, [] {});
  frame(2700, [&] { look(/* startLeft: */ false, 30_deg, 10_deg, 60_deg); });
  EXPECT_NEAR(theHeadMotionRequest.pan, -30_deg, 1e-5f);
  EXPECT_NEAR(theHeadMotionRequest.tilt, 10_deg, 1e-5f);
  EXPECT_NEAR(theHeadMotionRequest.speed, 60_deg, 1e-5f);
}

TEST_F(HeadSkillsTest, LookActiveLooksAtAKnownBallOrAround)
{
  auto& look = skill<Skills::LookActiveSkill>("LookActive");
  seeBall(Vector2f(1000.f, 1000.f));
  frame(100, [&] { look(); });
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::targetOnGroundMode);
  EXPECT_EQ(theHeadMotionRequest.target, Vector3f(1000.f, 1000.f, 50.f));
  frame(200, [&] { look(false, /* ignoreBall: */ true); });
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::panTiltMode);
  EXPECT_NEAR(theHeadMotionRequest.tilt, 23_deg, 1e-5f);
  EXPECT_NEAR(std::abs(theHeadMotionRequest.pan), 60_deg, 1e-5f);

  loseBall(5000);
  theTeamBallModel.isValid = true;
  theTeamBallModel.position = Vector2f(2000.f, 0.f);
  frame(300, [&] { look(); });
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::targetOnGroundMode);
  EXPECT_NEAR(theHeadMotionRequest.target.x(), 2000.f, 1e-2f);
  frame(400, [&] { look(false, false, /* onlyOwnBall: */ true); });
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::panTiltMode);
}

TEST_F(HeadSkillsTest, GoToBallHeadControlLooksAroundAtTheKickTargetOrAtTheBall)
{
  auto& look = skill<Skills::GoToBallHeadControlSkill>("GoToBallHeadControl");
  seeBall(Vector2f(450.f, 0.f));
  const Vector2f kickTarget(3000.f, 0.f);
  frame(100, [&] { look(1000.f, true, kickTarget); });
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::targetOnGroundMode);
  EXPECT_EQ(theHeadMotionRequest.target, Vector3f(450.f, 0.f, 50.f)); // look active, ball in view

  frame(200, [&] { look(450.f, true, kickTarget); });
  EXPECT_EQ(theHeadMotionRequest.target, Vector3f(3000.f, 0.f, 0.f));

  // An obstacle near the ball: back to the ball.
  Obstacle obstacle;
  obstacle.center = obstacle.left = obstacle.right = Vector2f(600.f, 100.f);
  theObstacleModel.obstacles.push_back(obstacle);
  frame(300, [&] { look(450.f, true, kickTarget); });
  EXPECT_EQ(theHeadMotionRequest.target, Vector3f(450.f, 0.f, 50.f));

  frame(400, [&] { look(200.f, true, kickTarget); });
  EXPECT_EQ(theHeadMotionRequest.target, Vector3f(450.f, 0.f, 50.f)); // look at ball
  theObstacleModel.obstacles.clear();
  frame(500, [&] { look(300.f, true, kickTarget); });
  EXPECT_EQ(theHeadMotionRequest.target, Vector3f(450.f, 0.f, 50.f)); // still (hysteresis)
  frame(600, [&] { look(450.f, false, kickTarget); });
  EXPECT_EQ(theHeadMotionRequest.target, Vector3f(450.f, 0.f, 50.f)); // kick target not allowed
}
