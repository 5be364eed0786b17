/**
 * @file DefenderPolicyTest.cpp
 *
 * Tests of the plugin's policy: evaluation of trees and forests (votes, ties), the structure
 * check, reading a policy with the framework's .cfg streams, and the shipped starting policy.
 */

#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "Tools/Streams/InStreams.h"
#include <gtest/gtest.h>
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
  EXPECT_EQ(policy.decide(state(0, 0, 0, -1)), DefenderAction::moveRight);
  EXPECT_EQ(policy.decide(state(0, 0, 0, 0)), DefenderAction::moveLeft) << "equal to the threshold goes above";
  EXPECT_EQ(policy.decide(state(0, 0, 0, 5, -500.f)), DefenderAction::moveDown);
}

TEST(DefenderPolicyTest, ForestVotesAndTiesGoToTheEarlierAction)
{
  DefenderPolicyTree up, stand;
  up.nodes = {leaf(DefenderAction::moveUp)};
  stand.nodes = {leaf(DefenderAction::stand)};
  DefenderPolicy policy;
  policy.trees = {sideTree(), up, up};
  EXPECT_EQ(policy.decide(state(0, 0, 0, -1)), DefenderAction::moveUp) << "two votes against one";
  policy.trees = {sideTree(), up};
  EXPECT_EQ(policy.decide(state(0, 0, 0, -1)), DefenderAction::moveUp) << "tie between moveUp and moveRight: the earlier action";
  policy.trees = {up, stand};
  EXPECT_EQ(policy.decide(state(0, 0, 0, 0)), DefenderAction::stand);
  EXPECT_EQ(DefenderPolicy().decide(state(0, 0, 0, 0)), DefenderAction::stand) << "an empty policy stands";
}

TEST(DefenderPolicyTest, CheckNamesWhatIsWrong)
{
  DefenderPolicy policy;
  EXPECT_EQ(policy.check(), "the policy has no trees");
  policy.trees.resize(1);
  EXPECT_EQ(policy.check(), "tree 0 has no nodes");
  policy.trees[0].nodes = {split(6, 0.f, 1, 2), leaf(DefenderAction::stand), leaf(DefenderAction::stand)};
  EXPECT_EQ(policy.check(), "tree 0 node 0: feature 6 does not exist (-1 for a leaf, 0 .. 5)");
  policy.trees[0].nodes = {split(1, 0.f, 1, 2), split(0, 0.f, 0, 2), leaf(DefenderAction::stand)};
  EXPECT_EQ(policy.check(), "tree 0 node 1: child 0 must be after the node and inside the tree (3 nodes)");
  policy.trees[0].nodes = {split(1, 0.f, 1, 3), leaf(DefenderAction::stand), leaf(DefenderAction::stand)};
  EXPECT_EQ(policy.check(), "tree 0 node 0: child 3 must be after the node and inside the tree (3 nodes)");
  // A malformed tree never loops or reads outside: the walk stops, and the tree does not vote.
  policy.trees[0].nodes = {split(1, 0.f, 0, 0)};
  EXPECT_EQ(policy.decide(state(0, 0, 0, 0)), DefenderAction::stand);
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
  EXPECT_EQ(policy.decide(state(1, 0, 0, 0)), DefenderAction::stand) << "a leaf with an unknown action does not vote";
  policy.trees[0].nodes[2] = leaf(DefenderAction::moveUp);
  policy.trees[0].nodes[0].feature = -2;
  EXPECT_EQ(policy.check(), "tree 0 node 0: feature -2 does not exist (-1 for a leaf, 0 .. 5)");
}

TEST(DefenderPolicyTest, ReadsFromCfgAndTheHandWrittenPolicyIsValid)
{
  InMapString stream("name = \"t\"; iteration = 3; trees = [{nodes = [{feature = 2; threshold = 100; below = 1; above = 2; action = stand;},"
                     "{feature = -1; threshold = 0; below = 0; above = 0; action = moveDown;}, {feature = -1; threshold = 0; below = 0; above = 0; action = moveUp;}];}];",
    "policy.cfg");
  DefenderPolicy policy;
  stream >> policy;
  EXPECT_EQ(policy.iteration, 3);
  EXPECT_EQ(policy.decide(state(0, 0, 50, 0)), DefenderAction::moveDown);
  EXPECT_EQ(policy.decide(state(0, 0, 150, 0)), DefenderAction::moveUp);

  InMapFile handWritten(std::string(MCSDA_SOURCE_DIR) + "/Tests/Data/Policies/handWritten.cfg");
  ASSERT_TRUE(handWritten.exists());
  DefenderPolicy starting;
  handWritten >> starting;
  EXPECT_EQ(starting.check(), "");
  EXPECT_EQ(starting.decide(state(-2000, 0, 0, 2000)), DefenderAction::moveLeft) << "keeps level with the ball";
  EXPECT_EQ(starting.decide(state(-2000, 0, 0, -2000)), DefenderAction::moveRight);
  EXPECT_EQ(starting.decide(state(-2000, 0, -3000, 0)), DefenderAction::moveDown) << "falls back";
  EXPECT_EQ(starting.decide(state(-2000, 0, 0, 0)), DefenderAction::stand);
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
