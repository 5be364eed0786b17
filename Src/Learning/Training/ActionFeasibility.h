/**
 * @file Learning/Training/ActionFeasibility.h
 *
 * Which actions the learner can take where it stands: as MCSDADefenderCard decides it, a move is
 * made only if a point `lookahead` along it is still within the field lines plus `margin`
 * (the card stands instead); stand is always feasible. Positions are in the own team's field frame.
 */

#pragma once

#include "Representations/BehaviorControl/DefenderAction.h"
#include "Representations/Configuration/FieldDimensions.h"
#include <cmath>

inline bool isFeasible(DefenderAction::Action action, const Vector2f& position, const FieldDimensions& field, float lookahead, float margin)
{
  if(action == DefenderAction::stand)
    return true;
  const Vector2f next = position + DefenderAction::direction(action) * lookahead;
  return std::abs(next.x()) <= field.xPosOpponentGroundLine + margin && std::abs(next.y()) <= field.yPosLeftSideline + margin;
}
