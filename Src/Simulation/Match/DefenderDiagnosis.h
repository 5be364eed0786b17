/**
 * @file Simulation/Match/DefenderDiagnosis.h
 *
 * Where a defender stood (issue 16's diagnosis, Docs/MCSDA.md): two heat maps of its reward
 * samples, its position on the field and its position relative to the ball, and for every goal
 * its team conceded the situation when the scoring team kicked its last shot before the goal
 * (or at the goal, if none came before it since the defending team last touched the ball).
 * Everything is in the defender's own team frame: its own goal at -x.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include <vector>

/** Counts of points in cells of cellSize mm over a 10 m x 7 m rectangle centred on the origin; a point outside counts in the nearest edge cell. */
struct PositionGrid
{
  static constexpr float cellSize = 500.f;
  static constexpr int columns = 20;
  static constexpr int rows = 14;

  std::vector<int> counts; /**< Row-major (row 0 at -y), empty while nothing was added. */

  void add(const Vector2f& point);
  void merge(const PositionGrid& other);
  int count(int column, int row) const { return counts.empty() ? 0 : counts[static_cast<std::size_t>(row * columns + column)]; }
  int total() const;
  /** The centre of a cell, mm. */
  static Vector2f cellCentre(int column, int row);
};

/** Where the defending team was when a goal against it was shot. */
struct ConcededGoalSituation
{
  Vector2f ball = Vector2f::Zero();
  Vector2f defender = Vector2f::Zero();
  Vector2f keeper = Vector2f::Zero();
  bool atShot = false; /**< The situation at the scoring team's last shot; false: at the goal itself. */
  float defenderToSegment = 0.f; /**< The defender's distance to the segment from the ball to its goal's centre, mm. */
};

struct DefenderDiagnosis
{
  PositionGrid onField; /**< The defender's position. */
  PositionGrid fromBall; /**< Its position minus the ball's. */
  std::vector<ConcededGoalSituation> concededGoals;

  void merge(const DefenderDiagnosis& other);
};
