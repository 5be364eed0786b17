/**
 * @file OpponentDefenderObserverTest.cpp
 *
 * Tests of the recognition heuristic: the velocity fit and the classification into the five
 * actions; mirroring of the state.
 */

#include "Modules/BehaviorControl/OpponentDefenderObserver/OpponentDefenderObserver.h"
#include <gtest/gtest.h>

TEST(OpponentDefenderObserverTest, ClassifiesByDominantAxisAndStandSpeed)
{
  EXPECT_EQ(OpponentDefenderObserver::classify(Vector2f(30.f, 30.f), 60.f), DefenderAction::stand);
  EXPECT_EQ(OpponentDefenderObserver::classify(Vector2f(200.f, 50.f), 60.f), DefenderAction::moveUp);
  EXPECT_EQ(OpponentDefenderObserver::classify(Vector2f(-200.f, 150.f), 60.f), DefenderAction::moveDown);
  EXPECT_EQ(OpponentDefenderObserver::classify(Vector2f(20.f, 150.f), 60.f), DefenderAction::moveLeft);
  EXPECT_EQ(OpponentDefenderObserver::classify(Vector2f(-100.f, -101.f), 60.f), DefenderAction::moveRight);
}

TEST(OpponentDefenderObserverTest, FitsTheVelocityOfNoisyLinearMotion)
{
  std::vector<unsigned> times;
  std::vector<Vector2f> positions;
  for(int i = 0; i < 15; ++i)
  {
    times.push_back(1000u + static_cast<unsigned>(i * 33));
    const float noise = (i % 2 ? 30.f : -30.f);
    positions.push_back(Vector2f(500.f, -200.f) + Vector2f(150.f, -40.f) * (static_cast<float>(i * 33) / 1000.f) + Vector2f(noise, -noise));
  }
  const Vector2f velocity = OpponentDefenderObserver::fitVelocity(times, positions);
  EXPECT_NEAR(velocity.x(), 150.f, 30.f);
  EXPECT_NEAR(velocity.y(), -40.f, 30.f);
  EXPECT_EQ(OpponentDefenderObserver::fitVelocity({5u}, {Vector2f(1.f, 1.f)}), Vector2f::Zero());
}

TEST(OpponentDefenderObserverTest, MirroredStateReadsAsOwnFrame)
{
  DefenderFeatures ours;
  ours.robot = Vector2f(3000.f, 500.f); // the opponent defender near its goal at positive x
  ours.ball = Vector2f(1000.f, -800.f);
  ours.ballVelocity = Vector2f(200.f, 0.f);
  const DefenderFeatures theirs = ours.mirrored();
  EXPECT_EQ(theirs.robot, Vector2f(-3000.f, -500.f)) << "in its own frame it is near its own goal";
  EXPECT_EQ(theirs.ball, Vector2f(-1000.f, 800.f));
  EXPECT_EQ(theirs.ballVelocity, Vector2f(-200.f, 0.f)) << "the ball comes towards its goal";
  EXPECT_EQ(theirs.mirrored().robot, ours.robot);
}

TEST(OpponentDefenderObserverTest, DistanceToTheBallGoalLine)
{
  const Vector2f ball(0.f, 0.f), goal(4500.f, 0.f);
  EXPECT_FLOAT_EQ(OpponentDefenderObserver::distanceToSegment(Vector2f(2000.f, 300.f), ball, goal), 300.f);
  EXPECT_FLOAT_EQ(OpponentDefenderObserver::distanceToSegment(Vector2f(5000.f, 0.f), ball, goal), 500.f) << "beyond the goal: to the end point";
  EXPECT_FLOAT_EQ(OpponentDefenderObserver::distanceToSegment(Vector2f(-300.f, 400.f), ball, goal), 500.f) << "behind the ball";
  EXPECT_FLOAT_EQ(OpponentDefenderObserver::distanceToSegment(Vector2f(3.f, 4.f), ball, ball), 5.f);
}
