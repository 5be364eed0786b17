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
