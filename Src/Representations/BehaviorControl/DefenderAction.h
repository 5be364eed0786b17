/**
 * @file Representations/BehaviorControl/DefenderAction.h
 *
 * The discrete actions of the MCSDA defender (Riccio, Capobianco, Nardi, RoboCup 2016) and the
 * action chosen in the current decision period.
 */

#pragma once

#include "Representations/BehaviorControl/DefenderFeatures.h"
#include "Tools/Math/Eigen.h"
#include "Tools/Streams/AutoStreamable.h"

STREAMABLE(DefenderAction,
{
  /** The five actions of the paper. Directions refer to the own team's field frame. */
  ENUM(Action,
  {,
    stand, /**< Stay where it is. */
    moveUp, /**< Walk towards the opponent goal (+x). */
    moveDown, /**< Walk towards the own goal (-x). */
    moveLeft, /**< Walk to the left (+y). */
    moveRight, /**< Walk to the right (-y). */
  });

  /** The walking direction of an action in the field frame: a unit vector, or zero for stand. */
  static Vector2f direction(Action action)
  {
    switch(action)
    {
      case moveUp:
        return Vector2f(1.f, 0.f);
      case moveDown:
        return Vector2f(-1.f, 0.f);
      case moveLeft:
        return Vector2f(0.f, 1.f);
      case moveRight:
        return Vector2f(0.f, -1.f);
      default:
        return Vector2f::Zero();
    }
  },

  (Action)(stand) chosenAction, /**< The action of the current decision period (not "action": a macro in option-style cards). */
  (unsigned)(0) timeWhenDecided, /**< When the action was chosen (ms); 0: not yet. */
  (DefenderFeatures) features, /**< The state it was chosen for. */
  (int)(0) decisionPeriod, /**< How long an action lasts (ms), the provider's parameter; 0: not provided yet. */
});
