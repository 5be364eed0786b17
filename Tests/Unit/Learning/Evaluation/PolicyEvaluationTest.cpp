/**
 * @file PolicyEvaluationTest.cpp
 *
 * Tests of the evaluation: confidence intervals against hand-computed ones, Student's t, and
 * evaluation matches that are deterministic, independent of the thread count, and played with
 * the given policy, and not changed by searching the defender's decisions.
 */

#include "Learning/Evaluation/PolicyEvaluation.h"
#include "Unit/Learning/Training/TrainingTestSupport.h"
#include <cmath>
#include <gtest/gtest.h>

using namespace TrainingTestSupport;

TEST(PolicyEvaluationTest, ConfidenceIntervalsUseStudentsT)
{
  const MeanInterval three = PolicyEvaluation::interval({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(three.mean, 2.0);
  EXPECT_NEAR(three.high - three.mean, 4.303 * 1.0 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(three.mean - three.low, three.high - three.mean, 1e-12);
  EXPECT_TRUE(three.hasInterval);
  EXPECT_FALSE(three.clipped);
  EXPECT_NEAR(PolicyEvaluation::studentT975(19), 2.093, 1e-9);
  EXPECT_NEAR(PolicyEvaluation::studentT975(1000), 1.962, 0.001);
  EXPECT_GT(PolicyEvaluation::studentT975(31), PolicyEvaluation::studentT975(1000));
  EXPECT_LT(PolicyEvaluation::studentT975(31), PolicyEvaluation::studentT975(30));
}

TEST(PolicyEvaluationTest, NoIntervalFromOneValue)
{
  const MeanInterval one = PolicyEvaluation::interval({0.5}, PolicyEvaluation::rewardBounds);
  EXPECT_EQ(one.mean, 0.5);
  EXPECT_EQ(one.count, 1);
  EXPECT_FALSE(one.hasInterval) << "a zero-width interval from one match would claim certainty";
  EXPECT_FALSE(PolicyEvaluation::interval({}, PolicyEvaluation::rewardBounds).hasInterval);
}

TEST(PolicyEvaluationTest, IntervalsOfBoundedQuantitiesStayWithinTheirBounds)
{
  // Two rewards near 1: the t-interval (12.706 standard errors wide on each side) passes 1.
  const MeanInterval reward = PolicyEvaluation::interval({0.9, 0.99}, PolicyEvaluation::rewardBounds);
  ASSERT_TRUE(reward.hasInterval);
  EXPECT_EQ(reward.high, PolicyEvaluation::rewardBounds.highest);
  EXPECT_NEAR(reward.low, 0.945 - 12.706 * 0.045, 1e-9) << "the t-interval's end where it is within the bounds";
  EXPECT_TRUE(reward.clipped);
  const MeanInterval difference = PolicyEvaluation::interval({-0.9, -0.8}, PolicyEvaluation::rewardDifferenceBounds);
  EXPECT_EQ(difference.low, PolicyEvaluation::rewardDifferenceBounds.lowest);
  EXPECT_NEAR(difference.high, -0.85 + 12.706 * 0.05, 1e-9);
  EXPECT_TRUE(difference.clipped);
  const MeanInterval inside = PolicyEvaluation::interval({0.4, 0.5, 0.6}, PolicyEvaluation::rewardBounds);
  EXPECT_FALSE(inside.clipped);
  EXPECT_NEAR(inside.high - inside.mean, 4.303 * 0.1 / std::sqrt(3.0), 1e-9) << "the t-interval itself where it stays inside";
}

TEST(PolicyEvaluationTest, MatchesAreDeterministicAndPlayedWithThePolicy)
{
  MatchSetup setup;
  setup.configDirectory = configDirectory();
  setup.scenarios = {"MCSDA", "DirectAttack"};
  setup.halfDuration = 30000;
  const std::vector<DefenderPolicy> policies = {constant(DefenderAction::stand), constant(DefenderAction::moveUp)};
  const auto one = PolicyEvaluation::play(setup, model(), policies, {3, 4}, 1);
  const auto two = PolicyEvaluation::play(setup, model(), policies, {3, 4}, 2);
  ASSERT_EQ(one.size(), 2u);
  for(std::size_t p = 0; p < 2; ++p)
    for(std::size_t s = 0; s < 2; ++s)
    {
      EXPECT_EQ(one[p][s].seed, s == 0 ? 3u : 4u);
      EXPECT_EQ(one[p][s].reward, two[p][s].reward);
      EXPECT_EQ(one[p][s].goalsConceded, two[p][s].goalsConceded);
      EXPECT_GT(one[p][s].reward, 0.0);
      EXPECT_LT(one[p][s].reward, 1.0);
    }
  EXPECT_NE(one[0][0].reward, one[1][0].reward) << "another policy, another defender";
}

TEST(PolicyEvaluationTest, SearchedMatchesAreTheSameAndCountTheDefendersDecisions)
{
  MatchSetup setup;
  setup.configDirectory = configDirectory();
  setup.scenarios = {"MCSDA", "DirectAttack"};
  setup.halfDuration = 30000;
  MCSDAParameters search = TrainingTestSupport::parameters();
  search.simulations = 2;
  const std::vector<DefenderPolicy> policies = {constant(DefenderAction::stand), constant(DefenderAction::moveUp)};
  const auto plain = PolicyEvaluation::play(setup, model(), policies, {5}, 2);
  const auto searched = PolicyEvaluation::play(setup, model(), policies, {5}, 2, {}, &search);
  for(std::size_t p = 0; p < policies.size(); ++p)
  {
    EXPECT_EQ(searched[p][0].reward, plain[p][0].reward) << "searching changes nothing in the match";
    EXPECT_EQ(searched[p][0].defenderInterceptions, plain[p][0].defenderInterceptions);
    EXPECT_EQ(searched[p][0].goalsConceded, plain[p][0].goalsConceded);
    EXPECT_EQ(plain[p][0].decisions, 0);
    // 60 s of play, a decision every 0.5 s while the defender is on the field.
    EXPECT_GT(searched[p][0].decisions, 60);
    EXPECT_LE(searched[p][0].decisions, 121);
    EXPECT_GE(searched[p][0].followed, 0);
    EXPECT_LE(searched[p][0].followed, searched[p][0].decisions);
  }
}
