/**
 * @file SimplifiedForwardModelTest.cpp
 *
 * Tests of the reward and the simplified forward model (the back-end simplified): the learner walks
 * its action's axis, the ball rolls and stops as the simulator's does, interceptions hold the
 * ball, opponents at the ball kick it towards the learner's goal, and rollouts prefer walking to
 * the ball.
 */

#include "Learning/Training/DefenderReward.h"
#include "Learning/Training/Rollouts/Simplified/SimplifiedForwardModel.h"
#include "Unit/Learning/Training/TrainingTestSupport.h"
#include <gtest/gtest.h>

using namespace TrainingTestSupport;

namespace
{
  SimplifiedModelParameters simplified()
  {
    return backendParameters<SimplifiedModelParameters>("simplified");
  }
}

TEST(DefenderRewardTest, OneAtTheBallZeroAtTheFieldDiagonal)
{
  EXPECT_FLOAT_EQ(defenderReward(Vector2f(100.f, 200.f), Vector2f(100.f, 200.f), 10000.f), 1.f);
  EXPECT_FLOAT_EQ(defenderReward(Vector2f(0.f, 0.f), Vector2f(6000.f, 8000.f), 10000.f), 0.f);
  EXPECT_FLOAT_EQ(defenderReward(Vector2f(0.f, 0.f), Vector2f(3000.f, 4000.f), 10000.f), 0.5f);
}

TEST(DefenderRewardTest, TheGoalSideTermPaysStandingBetweenBallAndGoal)
{
  const Vector2f goal(-4500.f, 0.f), ball(0.f, 0.f);
  const Geometry::Line ballToGoal(ball, goal - ball);
  EXPECT_FLOAT_EQ(Geometry::getDistanceToEdge(ballToGoal, Vector2f(-2000.f, 300.f)), 300.f);
  EXPECT_FLOAT_EQ(Geometry::getDistanceToEdge(ballToGoal, Vector2f(1000.f, 0.f)), 1000.f) << "behind the ball: to its end";
  RewardWeights paper;
  const Vector2f robot(-2000.f, 300.f);
  EXPECT_EQ(defenderReward(paper, robot, ball, goal, 10000.f), defenderReward(robot, ball, 10000.f)) << "the paper's weights: Eq. 2, bit for bit";
  RewardWeights goalSide;
  goalSide.ballProximity = 0.f;
  goalSide.goalSide = 1.f;
  EXPECT_FLOAT_EQ(defenderReward(goalSide, robot, ball, goal, 10000.f), 0.97f);
  // Between ball and goal beats the same distance from the ball beside it.
  EXPECT_GT(defenderReward(goalSide, Vector2f(-2000.f, 0.f), ball, goal, 10000.f), defenderReward(goalSide, Vector2f(0.f, 2000.f), ball, goal, 10000.f));
  RewardWeights both;
  both.goalSide = 2.f;
  EXPECT_FLOAT_EQ(defenderReward(both, robot, ball, goal, 10000.f), defenderReward(robot, ball, 10000.f) + 2.f * 0.97f);
}

TEST(SimplifiedForwardModelTest, TheLearnerWalksAlongItsActionsAxis)
{
  SimplifiedModelParameters parameters = simplified();
  parameters.learnerSpeedNoise = 0.f;
  parameters.learnerDriftNoise = 0.f;
  const SimplifiedForwardModel forwardModel(rolloutSettings(), parameters);
  SimRandom random(3);
  FOREACH_ENUM(DefenderAction::Action, action)
  {
    SimplifiedForwardModel::State state = forwardModel.initialState(start(Vector2f(-2000.f, 0.f), Vector2f(2000.f, 2000.f)));
    forwardModel.step(state, action, random);
    const Vector2f expected = Vector2f(-2000.f, 0.f) + DefenderAction::direction(action) * parameters.learnerSpeed * 0.5f;
    EXPECT_NEAR((state.learner - expected).norm(), 0.f, 1.f) << TypeRegistry::getEnumName(action);
  }
}

TEST(SimplifiedForwardModelTest, TheSecondTeamsLearnerIsModelledInItsOwnFrame)
{
  const SimplifiedForwardModel forwardModel(rolloutSettings(), simplified());
  const SimplifiedForwardModel::State state = forwardModel.initialState(start(Vector2f(2000.f, 500.f), Vector2f(-1000.f, -300.f), Vector2f(100.f, 0.f), 1));
  EXPECT_NEAR((state.learner - Vector2f(-2000.f, -500.f)).norm(), 0.f, 0.1f);
  EXPECT_NEAR((state.ball - Vector2f(1000.f, 300.f)).norm(), 0.f, 0.1f);
  EXPECT_NEAR((state.ballVelocity - Vector2f(-100.f, 0.f)).norm(), 0.f, 0.1f);
}

TEST(SimplifiedForwardModelTest, TheBallRollsWithTheSimulatorsDecelerationAndStops)
{
  const SimplifiedForwardModel forwardModel(rolloutSettings(), simplified());
  SimRandom random(5);
  SimplifiedForwardModel::State state = forwardModel.initialState(start(Vector2f(-4000.f, -2500.f), Vector2f(-2000.f, 0.f), Vector2f(700.f, 0.f)));
  const float deceleration = model().ballDeceleration;
  forwardModel.step(state, DefenderAction::stand, random); // 0.5 s
  EXPECT_NEAR(state.ballVelocity.x(), 700.f - deceleration * 0.5f, 1.f);
  EXPECT_NEAR(state.ball.x(), -2000.f + 700.f * 0.5f - deceleration * 0.125f, 2.f);
  for(int i = 0; i < 10; ++i)
    forwardModel.step(state, DefenderAction::stand, random);
  EXPECT_EQ(state.ballVelocity.norm(), 0.f);
  EXPECT_NEAR(state.ball.x(), -2000.f + 700.f * 700.f / (2.f * deceleration), 5.f);
}

TEST(SimplifiedForwardModelTest, AnInterceptedBallStaysWithTheLearner)
{
  const SimplifiedForwardModel forwardModel(rolloutSettings(), simplified());
  SimRandom random(5);
  SimplifiedForwardModel::State state = forwardModel.initialState(start(Vector2f(-2000.f, 0.f), Vector2f(-1900.f, 0.f), Vector2f(-800.f, 0.f)));
  forwardModel.step(state, DefenderAction::stand, random);
  EXPECT_EQ(state.ballVelocity.norm(), 0.f);
  EXPECT_NEAR(state.ball.x(), -1900.f, 1.f);
}

TEST(SimplifiedForwardModelTest, AnOpponentAtTheBallKicksItTowardsTheLearnersGoal)
{
  SimplifiedModelParameters parameters = simplified();
  parameters.kickProbability = 1.f;
  parameters.kickDirectionNoise = 0.f;
  const SimplifiedForwardModel forwardModel(rolloutSettings(), parameters);
  SimRandom random(9);
  SimplifiedForwardModel::State state;
  state.learner = Vector2f(-3500.f, 2000.f);
  state.ball = Vector2f(1000.f, 0.f);
  state.opponents = {Vector2f(1100.f, 0.f), Vector2f(4000.f, -2500.f)};
  forwardModel.step(state, DefenderAction::stand, random);
  EXPECT_LT(state.ball.x(), 1000.f - 200.f) << "kicked towards the own goal at negative x";
  EXPECT_LT(std::abs(std::abs(state.ballVelocity.angle()) - 3.14159265f), 0.1f);
  EXPECT_NEAR((state.opponents[1] - Vector2f(4000.f, -2500.f)).norm(), 0.f, 0.1f) << "far from the ball: it does not move";
}

TEST(SimplifiedForwardModelTest, RolloutsValueWalkingToTheBallHighest)
{
  const MCSDAParameters parameters = TrainingTestSupport::parameters();
  const SimplifiedForwardModel forwardModel(rolloutSettings(parameters), simplified());
  const DefenderPolicy standing = constant(DefenderAction::stand);
  const RolloutStart ballAhead = start(Vector2f(-3000.f, 0.f), Vector2f(-1000.f, 0.f));
  SimRandom random(11);
  float up = 0.f, down = 0.f, left = 0.f, stand = 0.f;
  for(int k = 0; k < 50; ++k)
  {
    up += forwardModel.rollout(ballAhead, DefenderAction::moveUp, standing, random);
    down += forwardModel.rollout(ballAhead, DefenderAction::moveDown, standing, random);
    left += forwardModel.rollout(ballAhead, DefenderAction::moveLeft, standing, random);
    stand += forwardModel.rollout(ballAhead, DefenderAction::stand, standing, random);
  }
  EXPECT_GT(up, stand);
  EXPECT_GT(stand, down);
  EXPECT_GT(up, left);
  EXPECT_LE(up / 50.f, static_cast<float>(parameters.horizon)) << "a sum of H rewards of at most 1";
}
