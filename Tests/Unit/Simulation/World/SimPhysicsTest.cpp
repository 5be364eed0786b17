/**
 * @file SimPhysicsTest.cpp
 *
 * Tests of the world's physics: the rolling ball's deceleration against the formula, no
 * tunnelling through robots or posts at the top kick speed, the walk limits, kicks.
 */

#include "Unit/Simulation/World/SimTestSupport.h"
#include "Simulation/World/SimMotion.h"
#include "Simulation/World/SimPhysics.h"
#include <gtest/gtest.h>
#include <cmath>

using SimTest::model;

TEST(SimPhysicsTest, BallDeceleratesAsTheFormulaSays)
{
  WorldState state = SimTest::emptyPlayingWorld();
  const float v0 = 1500.f, a = model().ballDeceleration;
  EXPECT_FLOAT_EQ(a, 350.f) << "ballSpecification.cfg: -0.35 m/s^2";
  state.ball.position = Vector2f(-2000.f, 0.f);
  state.ball.velocity = Vector2f(v0, 0.f);
  for(int step = 1; step <= 300; ++step)
  {
    SimPhysics::step(model(), state, 0.01f, nullptr);
    const float t = 0.01f * static_cast<float>(step);
    EXPECT_NEAR(state.ball.velocity.x(), v0 - a * t, 0.05f) << t;
    EXPECT_NEAR(state.ball.position.x(), -2000.f + v0 * t - 0.5f * a * t * t, 0.5f) << t;
  }
  // It stops after v0 / a seconds at v0^2 / (2 a).
  for(int step = 0; step < 300; ++step)
    SimPhysics::step(model(), state, 0.01f, nullptr);
  EXPECT_EQ(state.ball.velocity, Vector2f::Zero());
  EXPECT_NEAR(state.ball.position.x(), -2000.f + v0 * v0 / (2.f * a), 0.5f);
}

TEST(SimPhysicsTest, FastBallDoesNotPassThroughRobotsOrPosts)
{
  const float topSpeed = 1870.f * 1.5f; // the fastest kick with generous noise
  // A robot in the way from every direction.
  for(int angle = 0; angle < 360; angle += 15)
  {
    WorldState state = SimTest::emptyPlayingWorld();
    SimTest::place(state, 0, Pose2f(0.f, 1000.f, 0.f));
    const Vector2f direction(std::cos(angle * 3.14159265f / 180.f), std::sin(angle * 3.14159265f / 180.f));
    state.ball.position = Vector2f(1000.f, 0.f) - direction * 1000.f;
    state.ball.velocity = direction * topSpeed;
    for(int step = 0; step < 200; ++step)
    {
      SimPhysics::step(model(), state, 0.01f, nullptr);
      ASSERT_GE((state.ball.position - state.robots[0].pose.translation).norm(), model().robot.radius + model().ballRadius - 0.01f) << angle;
    }
    EXPECT_LT((state.ball.position - Vector2f(1000.f, 0.f)).dot(direction), 0.f) << "bounced back, angle " << angle;
  }
  // A goal post hit straight on.
  WorldState state = SimTest::emptyPlayingWorld();
  const Vector2f post = model().goalPosts[2];
  state.ball.position = post - Vector2f(1500.f, 0.f);
  state.ball.velocity = Vector2f(topSpeed, 0.f);
  for(int step = 0; step < 200; ++step)
  {
    SimPhysics::step(model(), state, 0.01f, nullptr);
    ASSERT_GE((state.ball.position - post).norm(), model().field.goalPostRadius + model().ballRadius - 0.01f);
  }
  EXPECT_LT(state.ball.position.x(), post.x());
}

TEST(SimPhysicsTest, BallStaysInsideTheNet)
{
  WorldState state = SimTest::emptyPlayingWorld();
  state.ball.position = Vector2f(4000.f, 200.f);
  state.ball.velocity = Vector2f(2500.f, 900.f);
  for(int step = 0; step < 400; ++step)
    SimPhysics::step(model(), state, 0.01f, nullptr);
  EXPECT_LE(state.ball.position.x(), model().field.xPosOpponentGoal - model().ballRadius + 0.01f);
  EXPECT_LE(std::abs(state.ball.position.y()), model().field.yPosLeftGoal - model().ballRadius + 0.01f);
  EXPECT_GT(state.ball.position.x(), model().field.xPosOpponentGroundLine);
}

TEST(SimPhysicsTest, RobotsRespectTheirSpeedLimits)
{
  const SimWalkParameters& walk = model().robot.walk;
  struct Case
  {
    Pose2f request;
    Vector2f limit;
  };
  for(const Pose2f& request : {Pose2f(0.f, 5000.f, 0.f), Pose2f(0.f, -5000.f, 0.f), Pose2f(0.f, 0.f, 5000.f), Pose2f(10.f, 0.f, 0.f), Pose2f(-3.f, 4000.f, 4000.f)})
  {
    WorldState state = SimTest::emptyPlayingWorld();
    SimTest::place(state, 0, Pose2f(0.f, -3000.f, -1000.f));
    state.robots[0].command.type = SimMotionCommand::walkAtSpeed;
    state.robots[0].command.speed = request;
    Pose2f previous = state.robots[0].pose;
    for(int step = 0; step < 300; ++step)
    {
      SimMotion::step(model(), state, 0, 0.01f, nullptr);
      const Pose2f& pose = state.robots[0].pose;
      const Vector2f relative = (pose.translation - previous.translation).rotated(-previous.rotation) / 0.01f;
      const float x = relative.x() / (relative.x() >= 0.f ? walk.maxForward : walk.maxBackward), y = relative.y() / walk.maxSideways;
      ASSERT_LE(x * x + y * y, 1.0001f + 2e-3f) << relative.transpose();
      ASSERT_LE(std::abs(Angle::normalize(pose.rotation - previous.rotation)) / 0.01f, walk.maxTurn * 1.0001f);
      previous = pose;
    }
  }
  // Accelerating from standstill takes time.
  WorldState state = SimTest::emptyPlayingWorld();
  SimTest::place(state, 0, Pose2f(0.f, 0.f, 0.f));
  state.robots[0].command.type = SimMotionCommand::walkAtSpeed;
  state.robots[0].command.speed = Pose2f(0.f, 250.f, 0.f);
  SimMotion::step(model(), state, 0, 0.01f, nullptr);
  EXPECT_NEAR(state.robots[0].speed.translation.x(), walk.acceleration * 0.01f, 1e-3f);
}

TEST(SimPhysicsTest, WalkToBallAndKickKicksTheBallTowardsTheTarget)
{
  WorldState state = SimTest::emptyPlayingWorld();
  SimTest::place(state, 0, Pose2f(0.f, -1500.f, 600.f));
  state.ball.position = Vector2f(0.f, 0.f);
  SimMotionCommand& command = state.robots[0].command;
  command.type = SimMotionCommand::walkToBallAndKick;
  command.ball = state.ball.position;
  command.direction = 0.f;
  command.kickType = KickInfo::walkForwardsLeft;
  command.kickPower = 1.f;
  command.speed = Pose2f(1.f, 1.f, 1.f);
  std::vector<SimEvent> events;
  bool kicked = false;
  for(int step = 0; step < 3000 && !kicked; ++step)
  {
    SimPhysics::step(model(), state, 0.01f, &events);
    state.time += 10;
    for(const SimEvent& event : events)
      kicked = kicked || event.type == SimEvent::kick;
  }
  ASSERT_TRUE(kicked);
  const float speed = state.ball.velocity.norm();
  EXPECT_NEAR(speed, 1180.f, 1180.f * 0.4f);
  EXPECT_LT(std::abs(std::atan2(state.ball.velocity.y(), state.ball.velocity.x())), 0.35f) << "towards +x";
  EXPECT_EQ(state.ball.lastTouch, 0);
}

TEST(SimPhysicsTest, KickPoseHasTheBallAtTheFoot)
{
  const Pose2f pose = SimMotion::kickPose(model(), Vector2f(1000.f, 500.f), 1.f, KickInfo::walkForwardsLeft);
  EXPECT_NEAR(pose.rotation, 1.f, 1e-5f);
  EXPECT_TRUE((pose * model().robot.kicks[KickInfo::walkForwardsLeft].ballOffset).isApprox(Vector2f(1000.f, 500.f), 1e-4f));
}

TEST(SimPhysicsTest, WalkingIntoTheBallPushesIt)
{
  WorldState state = SimTest::emptyPlayingWorld();
  SimTest::place(state, 0, Pose2f(0.f, -600.f, 0.f));
  state.ball.position = Vector2f(0.f, 0.f);
  state.robots[0].command.type = SimMotionCommand::walkAtSpeed;
  state.robots[0].command.speed = Pose2f(0.f, 250.f, 0.f);
  std::vector<SimEvent> events;
  for(int step = 0; step < 400; ++step)
  {
    SimPhysics::step(model(), state, 0.01f, &events);
    state.time += 10;
  }
  EXPECT_GT(state.ball.position.x(), 300.f);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().type, SimEvent::touch);
  EXPECT_EQ(events.front().robot, 0);
}
