/**
 * @file HeadToHeadTest.cpp
 *
 * Tests of the head-to-head protocol: each policy sits in its own team's defender, on the side
 * asked; swapping sides and policies swaps the per-side results; each seed is played twice, once
 * per side, independent of the thread count; the reward trace is the reward's samples per second.
 */

#include "Learning/Evaluation/HeadToHead.h"
#include "Learning/Policy/PolicyFile.h"
#include "Learning/Training/LearnerPolicy.h"
#include "Unit/Learning/Training/TrainingTestSupport.h"
#include <cmath>
#include <gtest/gtest.h>

using namespace TrainingTestSupport;

namespace
{
  MatchSetup shortMatch()
  {
    MatchSetup setup;
    setup.configDirectory = configDirectory();
    setup.scene = configDirectory() + "/Scenes/Game5vs5.ros2";
    setup.scenarios = {"MCSDA", "MCSDA"};
    setup.halfDuration = 15000;
    return setup;
  }

  DefenderPolicy imitation()
  {
    return PolicyFile::read(configDirectory() + "/Policies/mcsdaImitation.cfg");
  }

  void expectSame(const HeadToHeadSide& a, const HeadToHeadSide& b)
  {
    EXPECT_EQ(a.reward, b.reward);
    EXPECT_EQ(a.interceptions, b.interceptions);
    EXPECT_EQ(a.teamInterceptions, b.teamInterceptions);
    EXPECT_EQ(a.goals, b.goals);
    EXPECT_EQ(a.shots, b.shots);
    EXPECT_EQ(a.possession, b.possession);
  }
}

TEST(HeadToHeadTest, TheLearnerPolicySitsInTheLearnerTeamsDefender)
{
  const MatchSetup setup = shortMatch();
  const DefenderPolicy stand = constant(DefenderAction::stand), baseline = imitation();
  for(const int learnerTeam : {0, 1})
  {
    const HeadToHeadMatch result = HeadToHead::play(setup, model(), stand, baseline, 3, learnerTeam);
    EXPECT_EQ(result.seed, 3u);
    EXPECT_EQ(result.learnerTeam, learnerTeam);
    // The same match by hand: the standing policy in the learner team's defender.
    MatchSetup one = setup;
    one.seed = 3;
    Match match(one, model());
    const int learner = model().robotIndex(learnerTeam, model().defenderNumber), other = model().robotIndex(1 - learnerTeam, model().defenderNumber);
    installPolicy(match, learner, stand);
    installPolicy(match, other, baseline);
    match.run();
    const MatchStatistics& stats = match.statistics();
    EXPECT_EQ(result.learner.reward, stats.players()[learner].averageReward());
    EXPECT_EQ(result.baseline.reward, stats.players()[other].averageReward());
    EXPECT_EQ(result.learner.interceptions, stats.players()[learner].interceptions);
    EXPECT_EQ(result.learner.goals, stats.teams()[learnerTeam].goals);
    EXPECT_EQ(result.baseline.goals, stats.teams()[1 - learnerTeam].goals);
    EXPECT_NEAR(result.learner.possession, static_cast<double>(stats.teams()[learnerTeam].possession) / stats.playingTime(), 1e-12);
    EXPECT_NE(result.learner.reward, result.baseline.reward) << "a standing defender and the imitation one";
  }
}

TEST(HeadToHeadTest, SwappingSidesAndPoliciesSwapsThePerSideResults)
{
  const MatchSetup setup = shortMatch();
  const DefenderPolicy stand = constant(DefenderAction::stand), baseline = imitation();
  // Learner "stand" as the first team is the same match as learner "imitation" as the second.
  const HeadToHeadMatch first = HeadToHead::play(setup, model(), stand, baseline, 4, 0);
  const HeadToHeadMatch swapped = HeadToHead::play(setup, model(), baseline, stand, 4, 1);
  expectSame(first.learner, swapped.baseline);
  expectSame(first.baseline, swapped.learner);
  const HeadToHeadMatch otherSide = HeadToHead::play(setup, model(), stand, baseline, 4, 1);
  EXPECT_NE(first.learner.reward, otherSide.learner.reward) << "the other side is another match";
  EXPECT_THROW(HeadToHead::play(setup, model(), stand, baseline, 4, 2), std::invalid_argument);
}

TEST(HeadToHeadTest, EachSeedIsPlayedOncePerSideIndependentOfThreads)
{
  const MatchSetup setup = shortMatch();
  const std::vector<DefenderPolicy> learners = {constant(DefenderAction::stand), imitation()};
  const auto one = HeadToHead::play(setup, model(), learners, imitation(), {7, 8}, 1);
  const auto three = HeadToHead::play(setup, model(), learners, imitation(), {7, 8}, 3);
  ASSERT_EQ(one.size(), 2u);
  for(std::size_t p = 0; p < 2; ++p)
  {
    ASSERT_EQ(one[p].size(), 4u);
    for(std::size_t m = 0; m < 4; ++m)
    {
      EXPECT_EQ(one[p][m].seed, m < 2 ? 7u : 8u);
      EXPECT_EQ(one[p][m].learnerTeam, static_cast<int>(m % 2));
      expectSame(one[p][m].learner, three[p][m].learner);
      expectSame(one[p][m].baseline, three[p][m].baseline);
    }
  }
  // The imitation against itself: the second match of a seed is the first with the teams' roles swapped.
  expectSame(one[1][0].learner, one[1][1].baseline);
  expectSame(one[1][0].baseline, one[1][1].learner);
}

TEST(HeadToHeadTest, TracesAreTheRewardSamplesPerSecondOfPlay)
{
  const MatchSetup setup = shortMatch();
  const HeadToHeadMatch plain = HeadToHead::play(setup, model(), imitation(), constant(DefenderAction::stand), 5, 1);
  const HeadToHeadMatch traced = HeadToHead::play(setup, model(), imitation(), constant(DefenderAction::stand), 5, 1, true);
  EXPECT_TRUE(plain.learner.trace.empty());
  expectSame(plain.learner, traced.learner);
  for(const HeadToHeadSide* side : {&traced.learner, &traced.baseline})
  {
    EXPECT_EQ(side->trace.size(), 30u) << "30 s of play";
    double sum = 0.0;
    int seconds = 0;
    for(const double value : side->trace)
      if(!std::isnan(value))
      {
        EXPECT_GE(value, 0.0);
        EXPECT_LE(value, 1.0);
        sum += value;
        ++seconds;
      }
    ASSERT_GT(seconds, 20);
    // Two samples in every second (rewardSamplePeriod 500 ms): the seconds' mean is the match's.
    EXPECT_NEAR(sum / seconds, side->reward, 0.01);
  }
}
