/**
 * @file Simulation/Match/MatchReport.h
 *
 * The results of a match as text: the summary table that mcsda match prints (score, shots,
 * possession, touches, interceptions per team and per player, the defenders' average reward)
 * and the same as JSON.
 */

#pragma once

#include "Match.h"
#include <string>

namespace MatchReport
{
  /** The summary table, ending with a newline. */
  std::string table(const Match& match);

  /** A JSON object with the setup, the score and all statistics. */
  std::string json(const Match& match);
}
