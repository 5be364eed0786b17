/**
 * @file Simulation/Match/DefenderDiagnosis.cpp
 */

#include "DefenderDiagnosis.h"
#include <algorithm>
#include <cmath>
#include <numeric>

void PositionGrid::add(const Vector2f& point)
{
  if(counts.empty())
    counts.assign(static_cast<std::size_t>(rows * columns), 0);
  const auto cell = [](float value, int cells) { return std::clamp(static_cast<int>(std::floor(value / cellSize + cells / 2.f)), 0, cells - 1); };
  ++counts[static_cast<std::size_t>(cell(point.y(), rows) * columns + cell(point.x(), columns))];
}

void PositionGrid::merge(const PositionGrid& other)
{
  if(other.counts.empty())
    return;
  if(counts.empty())
    counts.assign(other.counts.size(), 0);
  for(std::size_t i = 0; i < counts.size(); ++i)
    counts[i] += other.counts[i];
}

int PositionGrid::total() const
{
  return std::accumulate(counts.begin(), counts.end(), 0);
}

Vector2f PositionGrid::cellCentre(int column, int row)
{
  return Vector2f((column + 0.5f - columns / 2.f) * cellSize, (row + 0.5f - rows / 2.f) * cellSize);
}

void DefenderDiagnosis::merge(const DefenderDiagnosis& other)
{
  onField.merge(other.onField);
  fromBall.merge(other.fromBall);
  concededGoals.insert(concededGoals.end(), other.concededGoals.begin(), other.concededGoals.end());
}
