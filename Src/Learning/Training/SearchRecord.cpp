/**
 * @file Learning/Training/SearchRecord.cpp
 */

#include "SearchRecord.h"
#include "Learning/SearchLog/SearchRecordPayload.h"
#include <algorithm>
#include <cmath>

static_assert(DefenderAction::numOfActions <= SearchRecordPayload::maxActions, "a search record holds every defender action");

MatchLogSearch searchRecord(const RolloutStart& state, const ActionValues& values, int iteration)
{
  MatchLogSearch search;
  search.time = state.world.time;
  search.iteration = static_cast<std::uint16_t>(std::clamp(iteration, 0, 65535));
  search.robot = static_cast<std::uint8_t>(state.learner);
  search.policyAction = static_cast<std::int8_t>(state.policyAction);
  search.best = static_cast<std::uint8_t>(values.best);
  FOREACH_ENUM(DefenderAction::Action, action)
  {
    if(std::isnan(values.values[action]))
      continue;
    MatchLogActionValue entry;
    entry.action = static_cast<std::uint8_t>(action);
    entry.value = values.values[action];
    for(const RolloutTrace& trace : values.traces[action])
    {
      MatchLogRollout rollout;
      rollout.value = trace.value;
      for(std::size_t p = 0; p < trace.learner.size() && p < SearchRecordPayload::maxRolloutPoints; ++p)
      {
        rollout.learner.push_back({trace.learner[p].x(), trace.learner[p].y()});
        rollout.ball.push_back({trace.ball[p].x(), trace.ball[p].y()});
      }
      entry.rollouts.push_back(rollout);
      if(entry.rollouts.size() == SearchRecordPayload::maxRollouts)
        break;
    }
    search.actions.push_back(entry);
  }
  return search;
}
