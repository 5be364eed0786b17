/**
 * @file HeadToHeadSummaryTest.cpp
 *
 * Tests of the head-to-head statistics against hand-computed values: the Student t interval, the
 * paired per-seed differences, wins/draws/losses, and the percentile bootstrap of the ratio
 * (deterministic, degenerate at the ratio for constant ratios, a hand-computable small case).
 */

#include "Learning/Evaluation/HeadToHeadSummary.h"
#include <cmath>
#include <gtest/gtest.h>

namespace
{
  HeadToHeadMatch match(std::uint64_t seed, int learnerTeam, double learnerReward, double baselineReward, int learnerInterceptions, int baselineInterceptions, int learnerGoals,
    int baselineGoals)
  {
    HeadToHeadMatch result;
    result.seed = seed;
    result.learnerTeam = learnerTeam;
    result.learner.reward = learnerReward;
    result.baseline.reward = baselineReward;
    result.learner.interceptions = learnerInterceptions;
    result.baseline.interceptions = baselineInterceptions;
    result.learner.goals = learnerGoals;
    result.baseline.goals = baselineGoals;
    return result;
  }
}

TEST(HeadToHeadSummaryTest, StudentTIntervalOfKnownValues)
{
  const MeanInterval interval = PolicyEvaluation::interval({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(interval.mean, 3.0);
  // The exact t(4) = 2.7764 gives [1.0368, 4.9632]; the table's 2.776 (3 decimals) moves the ends by 3e-4.
  EXPECT_NEAR(interval.low, 1.0368, 5e-4);
  EXPECT_NEAR(interval.high, 4.9632, 5e-4);
  EXPECT_NEAR(interval.high - interval.mean, 2.776 * std::sqrt(2.5 / 5.0), 1e-12) << "standard deviation sqrt(2.5), n = 5";
}

TEST(HeadToHeadSummaryTest, DifferencesArePairedPerSeed)
{
  const std::vector<HeadToHeadMatch> matches = {
    match(1, 0, 0.8, 0.6, 4, 2, 2, 1), match(1, 1, 0.7, 0.7, 2, 2, 0, 0), // seed 1: reward +0.1, interceptions +1, goals +1
    match(2, 0, 0.9, 0.6, 6, 1, 0, 1), match(2, 1, 0.8, 0.5, 4, 1, 1, 3), // seed 2: +0.3, +4, -3
    match(3, 0, 0.6, 0.6, 3, 3, 1, 1), match(3, 1, 0.7, 0.5, 1, 1, 2, 0), // seed 3: +0.1, 0, +2
  };
  const HeadToHeadSummary s = HeadToHeadSummaries::summarise(matches);
  EXPECT_EQ(s.pairs, 3);
  EXPECT_EQ(s.matches, 6);
  EXPECT_EQ(s.rewardDifference.count, 3) << "one difference per seed, not per match";
  EXPECT_NEAR(s.rewardDifference.mean, 0.5 / 3.0, 1e-12);
  // Differences 0.1, 0.3, 0.1: variance 0.04 / 3, standard error sqrt(0.04 / 3 / 3), t(2) = 4.303.
  EXPECT_NEAR(s.rewardDifference.high - s.rewardDifference.mean, 4.303 * std::sqrt(0.04 / 3.0 / 3.0), 1e-9);
  EXPECT_NEAR(s.interceptionDifference.mean, 5.0 / 3.0, 1e-12);
  EXPECT_NEAR(s.goalDifference.mean, 0.0, 1e-12);
  EXPECT_EQ(s.goalDifference.count, 3);
  EXPECT_EQ(s.learnerGoals, 6);
  EXPECT_EQ(s.baselineGoals, 6);
  EXPECT_EQ(s.wins, 2);
  EXPECT_EQ(s.draws, 2);
  EXPECT_EQ(s.losses, 2);
  EXPECT_EQ(s.learnerInterceptions, 20);
  EXPECT_EQ(s.baselineInterceptions, 10);
  EXPECT_DOUBLE_EQ(s.interceptionRatio.value, 2.0);
  EXPECT_EQ(s.reward.learner.count, 6);
  EXPECT_NEAR(s.reward.learner.mean, 4.5 / 6.0, 1e-12);
  EXPECT_NEAR(s.goals.baseline.mean, 1.0, 1e-12);
}

TEST(HeadToHeadSummaryTest, MatchesMustComeInPairsPerSeed)
{
  EXPECT_THROW(HeadToHeadSummaries::summarise({match(1, 0, 0.5, 0.5, 0, 0, 0, 0)}), std::invalid_argument);
  EXPECT_THROW(HeadToHeadSummaries::summarise({match(1, 0, 0.5, 0.5, 0, 0, 0, 0), match(2, 1, 0.5, 0.5, 0, 0, 0, 0)}), std::invalid_argument);
  EXPECT_THROW(HeadToHeadSummaries::summarise({match(1, 0, 0.5, 0.5, 0, 0, 0, 0), match(1, 0, 0.5, 0.5, 0, 0, 0, 0)}), std::invalid_argument);
}

TEST(HeadToHeadSummaryTest, BootstrapOfAConstantRatioIsDegenerateAtIt)
{
  const RatioInterval ratio = RatioBootstrap::interval({2, 4, 6, 10}, {1, 2, 3, 5});
  ASSERT_TRUE(ratio.hasInterval);
  EXPECT_DOUBLE_EQ(ratio.value, 2.0);
  EXPECT_DOUBLE_EQ(ratio.low, 2.0);
  EXPECT_DOUBLE_EQ(ratio.high, 2.0);
}

TEST(HeadToHeadSummaryTest, BootstrapOfTwoSeedsSpansTheirRatios)
{
  // Two seeds, ratios 1 and 3: a resample is {a, a} (ratio 1), {a, b} (2) or {b, b} (3), each of
  // the outer two with probability 1/4, far more than 2.5 %: the interval is [1, 3].
  const RatioInterval ratio = RatioBootstrap::interval({1, 3}, {1, 1});
  ASSERT_TRUE(ratio.hasInterval);
  EXPECT_DOUBLE_EQ(ratio.value, 2.0);
  EXPECT_DOUBLE_EQ(ratio.low, 1.0);
  EXPECT_DOUBLE_EQ(ratio.high, 3.0);
  // Twenty seeds, one of them with ratio 21 where the others have 1: P(a resample leaves it out) =
  // (19/20)^20 = 0.358 > 2.5 %, so the low end is the ratio without it, 1.
  std::vector<double> a(20, 1.0), b(20, 1.0);
  a[7] = 21.0;
  const RatioInterval skewed = RatioBootstrap::interval(a, b);
  EXPECT_DOUBLE_EQ(skewed.value, 2.0);
  EXPECT_DOUBLE_EQ(skewed.low, 1.0);
  EXPECT_GT(skewed.high, 3.0);
}

TEST(HeadToHeadSummaryTest, BootstrapIsDeterministicAndNeedsCounts)
{
  const std::vector<double> a = {3, 5, 2, 8, 1, 4}, b = {2, 2, 3, 1, 2, 4};
  const RatioInterval one = RatioBootstrap::interval(a, b), two = RatioBootstrap::interval(a, b);
  EXPECT_EQ(one.low, two.low);
  EXPECT_EQ(one.high, two.high);
  EXPECT_LT(one.low, one.value);
  EXPECT_GT(one.high, one.value);
  EXPECT_FALSE(RatioBootstrap::interval({1, 2}, {0, 0}).hasValue) << "no baseline interceptions: no ratio";
  const RatioInterval single = RatioBootstrap::interval({3}, {2});
  EXPECT_TRUE(single.hasValue);
  EXPECT_FALSE(single.hasInterval) << "one seed: no interval";
  EXPECT_THROW(RatioBootstrap::interval({1}, {1, 2}), std::invalid_argument);
}
