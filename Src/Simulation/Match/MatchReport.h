/**
 * @file Simulation/Match/MatchReport.h
 *
 * The results of a match as text: the summary table that mcsda match prints (score, shots,
 * possession, touches, interceptions per team and per player, the defenders' average reward)
 * and the same as JSON.
 */

#pragma once

#include "Match.h"
#include <nlohmann/json.hpp>
#include <string>

namespace MatchReport
{
  /** The summary table, ending with a newline. */
  std::string table(const Match& match);

  /** A JSON object with the setup, the score and all statistics (Docs/Schemas/match.schema.json). */
  nlohmann::json json(const Match& match);

  /** The statistics of a team as JSON. */
  nlohmann::json json(const TeamStatistics& team);

  /** The statistics of a player as JSON, with the robot's scene name; reward null without samples. */
  nlohmann::json json(const PlayerStatistics& player, const std::string& name);
}
