/**
 * @file Learning/SearchLog/SearchSummary.cpp
 */

#include "SearchSummary.h"
#include <algorithm>

void SearchSummary::add(const MatchLogSearch& search)
{
  first = decisions ? std::min(first, search.time) : search.time;
  last = decisions ? std::max(last, search.time) : search.time;
  ++decisions;
  followed += search.policyAction == search.best;
  const MatchLogActionValue* best = nullptr;
  const MatchLogActionValue* chosen = nullptr;
  for(const MatchLogActionValue& action : search.actions)
  {
    rollouts += action.rollouts.size();
    best = action.action == search.best ? &action : best;
    chosen = action.action == search.policyAction ? &action : chosen;
  }
  if(best && chosen)
  {
    loss += best->value - chosen->value;
    ++compared;
  }
}
