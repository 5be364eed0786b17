/**
 * @file DefenderPolicyTest.cpp
 *
 * Tests of the plugin's policy: evaluation of trees and forests (votes, ties), the structure
 * check, reading a policy with the framework's .cfg streams, and the shipped starting policy.
 */

#include "Unit/ConfiguredOwnGoal.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "Tools/Streams/InStreams.h"
#include <gtest/gtest.h>
#include <cmath>
#include <limits>

namespace
{
  DefenderPolicyNode leaf(DefenderAction::Action action)
  {
    DefenderPolicyNode node;
    node.feature = -1;
    node.action = action;
    return node;
  }

  DefenderPolicyNode split(int feature, float threshold, int below, int above)
  {
    DefenderPolicyNode node;
    node.feature = feature;
    node.threshold = threshold;
    node.below = below;
    node.above = above;
    return node;
  }

  DefenderFeatures state(float robotX, float robotY, float ballX, float ballY, float vx = 0.f, float vy = 0.f)
  {
    DefenderFeatures features;
    features.robot = Vector2f(robotX, robotY);
    features.ball = Vector2f(ballX, ballY);
    features.ballVelocity = Vector2f(vx, vy);
    return features;
  }

  /** A tree: ball y < 0 -> moveRight, else (ball vx < -100 -> moveDown, else moveLeft). */
  DefenderPolicyTree sideTree()
  {
    DefenderPolicyTree tree;
    tree.nodes = {split(3, 0.f, 1, 2), leaf(DefenderAction::moveRight), split(4, -100.f, 3, 4), leaf(DefenderAction::moveDown), leaf(DefenderAction::moveLeft)};
    return tree;
  }
}

TEST(DefenderPolicyTest, TreeFollowsItsSplits)
{
  DefenderPolicy policy;
  policy.trees = {sideTree()};
  EXPECT_EQ(policy.check(), "");
  EXPECT_EQ(policy.decide(state(0, 0, 0, -1), shippedOwnGoal()), DefenderAction::moveRight);
  EXPECT_EQ(policy.decide(state(0, 0, 0, 0), shippedOwnGoal()), DefenderAction::moveLeft) << "equal to the threshold goes above";
  EXPECT_EQ(policy.decide(state(0, 0, 0, 5, -500.f), shippedOwnGoal()), DefenderAction::moveDown);
}

TEST(DefenderPolicyTest, ForestVotesAndTiesGoToTheEarlierAction)
{
  DefenderPolicyTree up, stand;
  up.nodes = {leaf(DefenderAction::moveUp)};
  stand.nodes = {leaf(DefenderAction::stand)};
  DefenderPolicy policy;
  policy.trees = {sideTree(), up, up};
  EXPECT_EQ(policy.decide(state(0, 0, 0, -1), shippedOwnGoal()), DefenderAction::moveUp) << "two votes against one";
  policy.trees = {sideTree(), up};
  EXPECT_EQ(policy.decide(state(0, 0, 0, -1), shippedOwnGoal()), DefenderAction::moveUp) << "tie between moveUp and moveRight: the earlier action";
  policy.trees = {up, stand};
  EXPECT_EQ(policy.decide(state(0, 0, 0, 0), shippedOwnGoal()), DefenderAction::stand);
  EXPECT_EQ(DefenderPolicy().decide(state(0, 0, 0, 0), shippedOwnGoal()), DefenderAction::stand) << "an empty policy stands";
}

TEST(DefenderPolicyTest, CheckNamesWhatIsWrong)
{
  DefenderPolicy policy;
  EXPECT_EQ(policy.check(), "the policy has no trees");
  policy.trees.resize(1);
  EXPECT_EQ(policy.check(), "tree 0 has no nodes");
  policy.trees[0].nodes = {split(10, 0.f, 1, 2), leaf(DefenderAction::stand), leaf(DefenderAction::stand)};
  EXPECT_EQ(policy.check(), "tree 0 node 0: feature 10 does not exist (-1 for a leaf, 0 .. 9)");
  policy.trees[0].nodes = {split(1, 0.f, 1, 2), split(0, 0.f, 0, 2), leaf(DefenderAction::stand)};
  EXPECT_EQ(policy.check(), "tree 0 node 1: child 0 must be after the node and inside the tree (3 nodes)");
  policy.trees[0].nodes = {split(1, 0.f, 1, 3), leaf(DefenderAction::stand), leaf(DefenderAction::stand)};
  EXPECT_EQ(policy.check(), "tree 0 node 0: child 3 must be after the node and inside the tree (3 nodes)");
  // A malformed tree never loops or reads outside: the walk stops, and the tree does not vote.
  policy.trees[0].nodes = {split(1, 0.f, 0, 0)};
  EXPECT_EQ(policy.decide(state(0, 0, 0, 0), shippedOwnGoal()), DefenderAction::stand);
}

TEST(DefenderPolicyTest, CheckRefusesNonFiniteThresholdsUnknownActionsAndFeatures)
{
  DefenderPolicy policy;
  policy.trees.resize(1);
  policy.trees[0].nodes = {split(0, std::numeric_limits<float>::quiet_NaN(), 1, 2), leaf(DefenderAction::stand), leaf(DefenderAction::moveUp)};
  EXPECT_EQ(policy.check(), "tree 0 node 0: threshold nan must be finite");
  policy.trees[0].nodes[0].threshold = std::numeric_limits<float>::infinity();
  EXPECT_EQ(policy.check(), "tree 0 node 0: threshold inf must be finite");
  policy.trees[0].nodes[0].threshold = -std::numeric_limits<float>::infinity();
  EXPECT_EQ(policy.check(), "tree 0 node 0: threshold -inf must be finite");
  policy.trees[0].nodes[0].threshold = 0.f;
  EXPECT_EQ(policy.check(), "");
  policy.trees[0].nodes[2].action = static_cast<DefenderAction::Action>(DefenderAction::numOfActions);
  EXPECT_EQ(policy.check(), "tree 0 node 2: action 5 does not exist (0 .. 4)");
  EXPECT_EQ(policy.decide(state(1, 0, 0, 0), shippedOwnGoal()), DefenderAction::stand) << "a leaf with an unknown action does not vote";
  policy.trees[0].nodes[2] = leaf(DefenderAction::moveUp);
  policy.trees[0].nodes[0].feature = -2;
  EXPECT_EQ(policy.check(), "tree 0 node 0: feature -2 does not exist (-1 for a leaf, 0 .. 9)");
}

TEST(DefenderPolicyTest, ReadsFromCfgAndTheHandWrittenPolicyIsValid)
{
  InMapString stream("name = \"t\"; iteration = 3; trees = [{nodes = [{feature = 2; threshold = 100; below = 1; above = 2; action = stand;},"
                     "{feature = -1; threshold = 0; below = 0; above = 0; action = moveDown;}, {feature = -1; threshold = 0; below = 0; above = 0; action = moveUp;}];}];",
    "policy.cfg");
  DefenderPolicy policy;
  stream >> policy;
  EXPECT_EQ(policy.iteration, 3);
  EXPECT_EQ(policy.decide(state(0, 0, 50, 0), shippedOwnGoal()), DefenderAction::moveDown);
  EXPECT_EQ(policy.decide(state(0, 0, 150, 0), shippedOwnGoal()), DefenderAction::moveUp);

  InMapFile handWritten(std::string(MCSDA_SOURCE_DIR) + "/Tests/Data/Policies/handWritten.cfg");
  ASSERT_TRUE(handWritten.exists());
  DefenderPolicy starting;
  handWritten >> starting;
  EXPECT_EQ(starting.check(), "");
  EXPECT_EQ(starting.decide(state(-2000, 0, 0, 2000), shippedOwnGoal()), DefenderAction::moveLeft) << "keeps level with the ball";
  EXPECT_EQ(starting.decide(state(-2000, 0, 0, -2000), shippedOwnGoal()), DefenderAction::moveRight);
  EXPECT_EQ(starting.decide(state(-2000, 0, -3000, 0), shippedOwnGoal()), DefenderAction::moveDown) << "falls back";
  EXPECT_EQ(starting.decide(state(-2000, 0, 0, 0), shippedOwnGoal()), DefenderAction::stand);
}

TEST(DefenderPolicyTest, MalformedPolicyFileGivesFileAndLine)
{
  InMapString stream("name = \"t\";\niteration = 1;\ntrees = [{nodes = [{feature = 1; threshold = x; below = 1; above = 2; action = jump;}];}];\n", "bad.cfg");
  DefenderPolicy policy;
  try
  {
    stream >> policy;
    FAIL() << "no error";
  }
  catch(const ConfigError& error)
  {
    const std::string message = error.what();
    EXPECT_NE(message.find("bad.cfg:3:"), std::string::npos) << message;
    EXPECT_NE(message.find("jump"), std::string::npos) << message;
  }
}

TEST(DefenderPolicyTest, GoalLineFeaturesPlaceTheRobotRelativeToTheLineFromTheGoalToTheBall)
{
  const Vector2f goal(-4500.f, 0.f);
  DefenderFeatures features;
  features.ball = Vector2f(-500.f, 0.f); // 4 m straight out of the goal
  features.robot = Vector2f(-2500.f, 300.f);
  DefenderFeatureVector values = features.goalLineValues(goal);
  EXPECT_FLOAT_EQ(values[2], -500.f) << "the paper's six first";
  EXPECT_FLOAT_EQ(values[6], 300.f) << "300 mm left of the line";
  EXPECT_FLOAT_EQ(values[7], 0.5f) << "half-way from the goal to the ball";
  EXPECT_FLOAT_EQ(values[8], -2000.f);
  EXPECT_FLOAT_EQ(values[9], 300.f);
  // A diagonal line: the ball at (-500, 4000) from the goal at (-4500, 0); the robot on it, then beside it.
  features.ball = Vector2f(-500.f, 4000.f);
  features.robot = Vector2f(-2500.f, 2000.f);
  values = features.goalLineValues(goal);
  EXPECT_NEAR(values[6], 0.f, 1e-3f);
  EXPECT_NEAR(values[7], 0.5f, 1e-6f);
  features.robot = Vector2f(-2000.f, 1500.f); // to the right of the goal-to-ball direction
  EXPECT_NEAR(features.goalLineValues(goal)[6], -std::sqrt(2.f) * 500.f, 1e-2f);
  // A policy that splits on the offset walks back to the line from either side.
  DefenderPolicy policy;
  policy.trees.resize(1);
  policy.trees[0].nodes = {split(6, 0.f, 1, 2), leaf(DefenderAction::moveLeft), leaf(DefenderAction::moveRight)};
  EXPECT_EQ(policy.check(), "");
  EXPECT_TRUE(policy.usesGoalLine());
  EXPECT_EQ(policy.decide(features, goal), DefenderAction::moveLeft) << "right of the line: to the left";
  features.robot = Vector2f(-3000.f, 2500.f);
  EXPECT_EQ(policy.decide(features, goal), DefenderAction::moveRight);
}
