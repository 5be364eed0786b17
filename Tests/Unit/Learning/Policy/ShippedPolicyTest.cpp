/**
 * @file ShippedPolicyTest.cpp
 *
 * The shipped policy Config/Policies/mcsdaDefender.cfg is the preset goalSide's (issue 16): beside
 * the segment from the ball to its own goal, it walks back towards that segment far more often than
 * the imitation policy does; and it is a policy of MCSDA iteration 500.
 */

#include "Unit/ConfiguredOwnGoal.h"
#include "Learning/Policy/PolicyFile.h"
#include "Representations/BehaviorControl/DefenderAction.h"
#include "Tools/Math/Geometry.h"
#include <gtest/gtest.h>
#include <string>

namespace
{
  // The standard SPL field of Config/Locations/Default/fieldDimensions.cfg, own goal at -x.
  constexpr float halfLength = 4500.f, halfWidth = 3000.f;

  float toSegment(const Vector2f& point, const Vector2f& ball, const Vector2f& goal)
  {
    return Geometry::getDistanceToEdge(Geometry::Line(ball, goal - ball), point);
  }

  /**
   * Of still-ball states with the defender 800 or 1500 mm beside the segment from the ball to its
   * goal (a third or two thirds of the way from the goal), the share in which one step of 300 mm
   * in the direction of the policy's action brings it nearer to the segment.
   */
  double shareTowardsSegment(const DefenderPolicy& policy)
  {
    const Vector2f goal(-halfLength, 0.f);
    int towards = 0, states = 0;
    for(float x = -3000.f; x <= 3000.f; x += 500.f)
      for(float y = -2500.f; y <= 2500.f; y += 500.f)
        for(float along : {1.f / 3.f, 2.f / 3.f})
          for(float side : {-1.f, 1.f})
            for(float offset : {800.f, 1500.f})
            {
              const Vector2f ball(x, y), toBall = ball - goal;
              const Vector2f robot = goal + along * toBall + side * offset * Vector2f(-toBall.y(), toBall.x()).normalized();
              if(std::abs(robot.x()) > halfLength || std::abs(robot.y()) > halfWidth)
                continue;
              DefenderFeatures features;
              features.robot = robot;
              features.ball = ball;
              const Vector2f next = robot + 300.f * DefenderAction::direction(policy.decide(features, shippedOwnGoal()));
              towards += toSegment(next, ball, goal) < toSegment(robot, ball, goal);
              ++states;
            }
    return static_cast<double>(towards) / states;
  }

  DefenderPolicy policy(const std::string& file) { return PolicyFile::read(std::string(MCSDA_SOURCE_DIR) + "/Config/Policies/" + file); }
}

TEST(ShippedPolicyTest, WalksBackTowardsTheBallGoalSegment)
{
  const DefenderPolicy shipped = policy("mcsdaDefender.cfg"), imitation = policy("mcsdaImitation.cfg"), paper = policy("mcsdaIteration500.cfg");
  EXPECT_EQ(shipped.iteration, 500);
  const double goalSide = shareTowardsSegment(shipped), imitated = shareTowardsSegment(imitation), nearBall = shareTowardsSegment(paper);
  // Measured 2026-12-22: 96 % of the states, the imitation policy 37 %, the paper's reward's iteration 500 59 %.
  EXPECT_GT(goalSide, 0.9) << "the shipped policy's share " << goalSide;
  EXPECT_GT(goalSide, imitated + 0.4) << "shipped " << goalSide << ", imitation " << imitated;
  EXPECT_GT(goalSide, nearBall + 0.25) << "shipped " << goalSide << ", the paper's reward " << nearBall;
  EXPECT_TRUE(shipped.usesGoalLine()) << "the preset goalSide's features";
}
