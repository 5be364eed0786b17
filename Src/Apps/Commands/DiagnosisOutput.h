/**
 * @file Apps/Commands/DiagnosisOutput.h
 *
 * Where a defender stood (DefenderDiagnosis) as the evaluation commands output it: its heat maps
 * and conceded-goal situations as JSON, and one line summing up the conceded goals.
 */

#pragma once

#include "Simulation/Match/DefenderDiagnosis.h"
#include <nlohmann/json.hpp>
#include <string>

namespace DiagnosisOutput
{
  /**
   * {"cellSize", "columns", "rows", "onField", "fromBall", "concededGoals"}: the grids as arrays of
   * rows (row 0 at -y) of counts (empty while nothing was counted), the goals as {"ball", "defender",
   * "keeper": [x, y], "atShot", "defenderToSegment", "goalSide"}; mm in the defender's team frame.
   */
  nlohmann::json json(const DefenderDiagnosis& diagnosis);

  /**
   * "at the N goals conceded (S at a shot): the defender goal-side in G (P %), on average D mm from
   * the segment from the ball to its goal and B mm from the ball", or "no goals conceded".
   */
  std::string concededGoals(const DefenderDiagnosis& diagnosis);
}
