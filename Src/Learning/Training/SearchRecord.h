/**
 * @file Learning/Training/SearchRecord.h
 *
 * The Monte Carlo search of a labelled roll-in state as a match log record (MatchLogSearch):
 * every evaluated action with its value and the courses of its K rollouts, so that a replay
 * shows the decision as the paper's Fig. 2 does.
 */

#pragma once

#include "RolloutEvaluator.h"
#include "RolloutStart.h"
#include "Simulation/Match/MatchLogSearch.h"

/** The record of a state's search; values must have been evaluated with traces. It keeps at most the format's 255 rollouts of 255 points per action. */
MatchLogSearch searchRecord(const RolloutStart& state, const ActionValues& values, int iteration);
