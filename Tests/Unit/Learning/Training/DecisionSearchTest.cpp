/**
 * @file DecisionSearchTest.cpp
 *
 * Tests of the search of a match's MCSDA decisions (mcsda match --search): one search per decision
 * of the MCSDA defender in PLAYING, of the action it chose, starting where it stood, with K
 * rollouts of H + 1 points per feasible action; the match is the same with or without it, and the
 * searches the same for the same match (on 1 and 2 threads).
 */

#include "Learning/Training/DecisionSearch.h"
#include "Unit/Learning/Training/TrainingTestSupport.h"
#include <gtest/gtest.h>

using namespace TrainingTestSupport;

namespace
{
  MatchSetup setup()
  {
    MatchSetup result;
    result.configDirectory = configDirectory();
    result.scenarios = {"MCSDA", "DirectAttack"};
    result.seed = 3;
    result.startPlaying = true;
    return result;
  }

  constexpr unsigned playTime = 12000; // ms
}

TEST(DecisionSearchTest, EveryDecisionInPlayingIsSearchedAndTheMatchStaysTheSame)
{
  MCSDAParameters parameters = TrainingTestSupport::parameters();
  parameters.simulations = 3;
  Match searched(setup(), model()), plain(setup(), model());
  DecisionSearch search(searched, parameters, 2);
  const int defender = model().robotIndex(0, model().defenderNumber);
  unsigned lastDecision = 0;
  int decisions = 0;
  std::vector<MatchLogSearch> searches;
  while(searched.state().time < playTime && searched.step())
  {
    plain.step();
    const std::vector<MatchLogSearch> found = search.searchLastStep(searched);
    const DefenderAction* decision = searched.robot(defender).defenderAction();
    ASSERT_NE(decision, nullptr);
    const bool decided = decision->timeWhenDecided != lastDecision;
    lastDecision = decision->timeWhenDecided;
    const bool counted = decided && searched.state().game.state == STATE_PLAYING && searched.state().robots[defender].phase != SimRobotState::offField;
    ASSERT_EQ(found.size(), counted ? 1u : 0u) << "at " << searched.state().time << " ms";
    if(!counted)
      continue;
    ++decisions;
    const MatchLogSearch& s = found[0];
    EXPECT_EQ(s.time, searched.state().time);
    EXPECT_EQ(s.robot, defender);
    EXPECT_EQ(s.policyAction, decision->chosenAction);
    EXPECT_GE(s.actions.size(), 2u);
    for(const MatchLogActionValue& action : s.actions)
    {
      ASSERT_EQ(static_cast<int>(action.rollouts.size()), parameters.simulations);
      for(const MatchLogRollout& rollout : action.rollouts)
      {
        ASSERT_EQ(static_cast<int>(rollout.learner.size()), parameters.horizon + 1);
        EXPECT_NEAR(rollout.learner[0].x, searched.state().robots[defender].pose.translation.x(), 1.f);
        EXPECT_NEAR(rollout.learner[0].y, searched.state().robots[defender].pose.translation.y(), 1.f);
      }
    }
    searches.push_back(s);
  }
  EXPECT_GE(decisions, static_cast<int>(playTime / static_cast<unsigned>(parameters.decisionPeriod)) - 4) << "a decision every period";

  // Reading the match changed nothing in it.
  for(int i = 0; i < searched.state().robotCount; ++i)
  {
    EXPECT_EQ(searched.state().robots[i].pose.translation, plain.state().robots[i].pose.translation) << i;
    EXPECT_EQ(searched.state().robots[i].pose.rotation, plain.state().robots[i].pose.rotation) << i;
  }
  EXPECT_EQ(searched.state().ball.position, plain.state().ball.position);

  // The same match searched again gives the same searches.
  Match again(setup(), model());
  DecisionSearch searchAgain(again, parameters, 1);
  std::vector<MatchLogSearch> repeated;
  while(again.state().time < playTime && again.step())
    for(const MatchLogSearch& s : searchAgain.searchLastStep(again))
      repeated.push_back(s);
  ASSERT_EQ(repeated.size(), searches.size());
  for(std::size_t i = 0; i < searches.size(); ++i)
  {
    ASSERT_EQ(repeated[i].actions.size(), searches[i].actions.size());
    EXPECT_EQ(repeated[i].best, searches[i].best);
    for(std::size_t a = 0; a < searches[i].actions.size(); ++a)
      EXPECT_EQ(repeated[i].actions[a].value, searches[i].actions[a].value) << i;
  }
}

TEST(DecisionSearchTest, WithFullMatchEveryDecisionIsSearchedFromASnapshotAlikeOnOneAndTwoThreads)
{
  MCSDAParameters parameters = TrainingTestSupport::parameters();
  parameters.simulations = 2;
  parameters.backend = "fullMatch";
  const int defender = model().robotIndex(0, model().defenderNumber);
  auto searchFor = [&](int threads) {
    Match match(setup(), model());
    DecisionSearch search(match, parameters, threads);
    std::vector<MatchLogSearch> searches;
    for(search.beforeStep(match); match.state().time < 4000 && match.step(); search.beforeStep(match))
      for(const MatchLogSearch& s : search.searchLastStep(match))
      {
        EXPECT_EQ(s.robot, defender);
        for(const MatchLogActionValue& action : s.actions)
          for(const MatchLogRollout& rollout : action.rollouts)
            EXPECT_NEAR(rollout.learner[0].x, match.state().robots[defender].pose.translation.x(), 10.f) << "the rollouts start where the defender decided";
        searches.push_back(s);
      }
    return searches;
  };
  const std::vector<MatchLogSearch> one = searchFor(1), two = searchFor(2);
  ASSERT_GE(one.size(), 5u);
  ASSERT_EQ(two.size(), one.size());
  for(std::size_t i = 0; i < one.size(); ++i)
  {
    EXPECT_EQ(two[i].best, one[i].best);
    ASSERT_EQ(two[i].actions.size(), one[i].actions.size());
    for(std::size_t a = 0; a < one[i].actions.size(); ++a)
      EXPECT_EQ(two[i].actions[a].value, one[i].actions[a].value) << i;
  }
}
