/**
 * @file Learning/SearchLog/SearchRecordPayload.cpp
 *
 * Encoding and decoding side by side, field by field, so that both follow the same layout.
 */

#include "SearchRecordPayload.h"
#include "Simulation/Match/MatchLogPayload.h"
#include "Tools/Streams/BinaryRecord.h"
#include <cmath>
#include <stdexcept>

namespace
{
  using namespace SearchRecordPayload;

  /** What is wrong with the structure of a search, empty if nothing. */
  std::string searchProblem(const MatchLogSearch& search)
  {
    if(search.actions.empty() || search.actions.size() > maxActions)
      return "a search with " + std::to_string(search.actions.size()) + " actions (1 to " + std::to_string(maxActions) + ")";
    if(search.policyAction < -1 || search.policyAction >= static_cast<int>(maxActions))
      return "a search whose policy action is " + std::to_string(search.policyAction) + " (-1 to " + std::to_string(maxActions - 1) + ")";
    bool bestEvaluated = false;
    for(std::size_t a = 0; a < search.actions.size(); ++a)
    {
      const MatchLogActionValue& action = search.actions[a];
      if(action.action >= maxActions || (a > 0 && action.action <= search.actions[a - 1].action))
        return "a search whose action " + std::to_string(a + 1) + " is " + std::to_string(action.action) + " (actions are 0 to " + std::to_string(maxActions - 1) + ", each once, in increasing order)";
      bestEvaluated |= action.action == search.best;
      if(!std::isfinite(action.value))
        return "a search whose action " + std::to_string(action.action) + " has the value " + std::to_string(action.value);
      if(action.rollouts.empty() || action.rollouts.size() > maxRollouts)
        return "a search whose action " + std::to_string(action.action) + " has " + std::to_string(action.rollouts.size()) + " rollouts (1 to " + std::to_string(maxRollouts) + ")";
      for(std::size_t k = 0; k < action.rollouts.size(); ++k)
      {
        const MatchLogRollout& rollout = action.rollouts[k];
        const std::string which = "rollout " + std::to_string(k + 1) + " of action " + std::to_string(action.action);
        if(rollout.learner.empty() || rollout.learner.size() > maxRolloutPoints || rollout.ball.size() != rollout.learner.size())
          return "a search whose " + which + " has " + std::to_string(rollout.learner.size()) + " learner and " + std::to_string(rollout.ball.size()) + " ball points (as many, 1 to " + std::to_string(maxRolloutPoints) + ")";
        bool finite = std::isfinite(rollout.value);
        for(std::size_t p = 0; p < rollout.learner.size(); ++p)
          finite = finite && std::isfinite(rollout.learner[p].x) && std::isfinite(rollout.learner[p].y) && std::isfinite(rollout.ball[p].x) && std::isfinite(rollout.ball[p].y);
        if(!finite)
          return "a search whose " + which + " has a value or point that is not a finite number";
      }
    }
    if(!bestEvaluated)
      return "a search whose best action " + std::to_string(search.best) + " is not one it evaluated";
    return "";
  }
}

void SearchRecordPayload::append(std::string& bytes, const MatchLogSearch& search, std::size_t robots)
{
  if(search.robot >= robots)
    throw std::invalid_argument("a search of robot index " + std::to_string(search.robot) + ", the header names " + std::to_string(robots) + " robots");
  const std::string problem = searchProblem(search);
  if(!problem.empty())
    throw std::invalid_argument(problem);
  BinaryWriter out(bytes);
  out.u32(search.time);
  out.u16(search.iteration);
  out.u8(search.robot);
  out.i8(search.policyAction);
  out.u8(search.best);
  out.u8(static_cast<std::uint8_t>(search.actions.size()));
  for(const MatchLogActionValue& action : search.actions)
  {
    out.u8(action.action);
    out.f32(action.value);
    out.u8(static_cast<std::uint8_t>(action.rollouts.size()));
    for(const MatchLogRollout& rollout : action.rollouts)
    {
      out.f32(rollout.value);
      out.u8(static_cast<std::uint8_t>(rollout.learner.size()));
      for(std::size_t p = 0; p < rollout.learner.size(); ++p)
      {
        out.f32(rollout.learner[p].x);
        out.f32(rollout.learner[p].y);
        out.f32(rollout.ball[p].x);
        out.f32(rollout.ball[p].y);
      }
    }
  }
}

MatchLogSearch SearchRecordPayload::decode(const char* data, std::size_t size, std::size_t robots)
{
  BinaryReader in = MatchLogPayload::reader(data, size, "search", "the decision fields");
  MatchLogSearch search;
  search.time = in.u32();
  search.iteration = in.u16();
  const std::size_t robotPosition = in.position();
  search.robot = in.u8();
  if(search.robot >= robots)
    in.fail(robotPosition, "the search is of robot index " + std::to_string(search.robot) + ", the header names " + std::to_string(robots) + " robots");
  search.policyAction = in.i8();
  search.best = in.u8();
  search.actions.resize(in.u8());
  for(std::size_t a = 0; a < search.actions.size(); ++a)
  {
    MatchLogActionValue& action = search.actions[a];
    in.part = "action " + std::to_string(a + 1) + " of " + std::to_string(search.actions.size());
    action.action = in.u8();
    action.value = in.f32();
    action.rollouts.resize(in.u8());
    for(std::size_t k = 0; k < action.rollouts.size(); ++k)
    {
      in.part = "rollout " + std::to_string(k + 1) + " of action " + std::to_string(a + 1);
      MatchLogRollout& rollout = action.rollouts[k];
      rollout.value = in.f32();
      const std::size_t points = in.u8();
      rollout.learner.resize(points);
      rollout.ball.resize(points);
      for(std::size_t p = 0; p < points; ++p)
      {
        rollout.learner[p].x = in.f32();
        rollout.learner[p].y = in.f32();
        rollout.ball[p].x = in.f32();
        rollout.ball[p].y = in.f32();
      }
    }
  }
  in.part = "its " + std::to_string(search.actions.size()) + " actions";
  in.finish();
  const std::string problem = searchProblem(search);
  if(!problem.empty())
    in.fail(0, problem);
  return search;
}
