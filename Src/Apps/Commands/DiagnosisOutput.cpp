/**
 * @file Apps/Commands/DiagnosisOutput.cpp
 */

#include "DiagnosisOutput.h"
#include "Simulation/Match/MatchStatistics.h"
#include "Results.h"

namespace
{
  nlohmann::json grid(const PositionGrid& positions)
  {
    nlohmann::json rows = nlohmann::json::array();
    if(!positions.counts.empty())
      for(int row = 0; row < PositionGrid::rows; ++row)
      {
        nlohmann::json cells = nlohmann::json::array();
        for(int column = 0; column < PositionGrid::columns; ++column)
          cells.push_back(positions.count(column, row));
        rows.push_back(cells);
      }
    return rows;
  }

  nlohmann::json point(const Vector2f& p) { return {p.x(), p.y()}; }
}

nlohmann::json DiagnosisOutput::json(const DefenderDiagnosis& diagnosis)
{
  nlohmann::json goals = nlohmann::json::array();
  for(const ConcededGoalSituation& goal : diagnosis.concededGoals)
    goals.push_back({{"ball", point(goal.ball)}, {"defender", point(goal.defender)}, {"keeper", point(goal.keeper)}, {"atShot", goal.atShot},
      {"defenderToSegment", goal.defenderToSegment}, {"goalSide", goal.defenderToSegment <= MatchStatistics::goalSideWidth}});
  return {{"cellSize", PositionGrid::cellSize}, {"columns", PositionGrid::columns}, {"rows", PositionGrid::rows}, {"onField", grid(diagnosis.onField)},
    {"fromBall", grid(diagnosis.fromBall)}, {"concededGoals", goals}};
}

std::string DiagnosisOutput::concededGoals(const DefenderDiagnosis& diagnosis)
{
  const std::vector<ConcededGoalSituation>& goals = diagnosis.concededGoals;
  if(goals.empty())
    return "no goals conceded";
  int atShot = 0, goalSide = 0;
  double toSegment = 0.0, toBall = 0.0;
  for(const ConcededGoalSituation& goal : goals)
  {
    atShot += goal.atShot;
    goalSide += goal.defenderToSegment <= MatchStatistics::goalSideWidth;
    toSegment += goal.defenderToSegment;
    toBall += (goal.defender - goal.ball).norm();
  }
  const double n = static_cast<double>(goals.size());
  return Figures::format("at the %zu goals conceded (%d at a shot, the others at the goal): the defender goal-side in %d (%.0f %%), on average %.0f mm from the segment from the ball to its goal and %.0f mm from the ball",
    goals.size(), atShot, goalSide, 100.0 * goalSide / n, toSegment / n, toBall / n);
}
