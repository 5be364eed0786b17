/**
 * @file PolicyEvaluationTest.cpp
 *
 * Tests of the evaluation: confidence intervals against hand-computed ones, Student's t, and
 * evaluation matches that are deterministic, independent of the thread count, and played with
 * the given policy.
 */

#include "Learning/Evaluation/PolicyEvaluation.h"
#include "TrainingTestSupport.h"
#include <cmath>
#include <gtest/gtest.h>

using namespace TrainingTestSupport;

TEST(PolicyEvaluationTest, ConfidenceIntervalsUseStudentsT)
{
  const MeanInterval three = PolicyEvaluation::interval({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(three.mean, 2.0);
  EXPECT_NEAR(three.high - three.mean, 4.303 * 1.0 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(three.mean - three.low, three.high - three.mean, 1e-12);
  const MeanInterval one = PolicyEvaluation::interval({0.5});
  EXPECT_EQ(one.low, 0.5);
  EXPECT_EQ(one.high, 0.5);
  EXPECT_NEAR(PolicyEvaluation::studentT975(19), 2.093, 1e-9);
  EXPECT_NEAR(PolicyEvaluation::studentT975(1000), 1.962, 0.001);
  EXPECT_GT(PolicyEvaluation::studentT975(31), PolicyEvaluation::studentT975(1000));
  EXPECT_LT(PolicyEvaluation::studentT975(31), PolicyEvaluation::studentT975(30));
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
