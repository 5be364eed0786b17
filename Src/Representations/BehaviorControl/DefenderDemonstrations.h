/**
 * @file Representations/BehaviorControl/DefenderDemonstrations.h
 *
 * What the robot learned by watching the opponent team's defender: one demonstration per
 * decision period, the opponent's state (as DefenderFeatures in the opponent's own field frame,
 * so that it reads like our defender's state) and the action it took, mapped to ours.
 */

#pragma once

#include "Representations/BehaviorControl/DefenderAction.h"
#include "Representations/BehaviorControl/DefenderFeatures.h"
#include "Tools/Math/Eigen.h"
#include "Tools/Streams/AutoStreamable.h"

STREAMABLE(DefenderDemonstration,
{,
  (DefenderFeatures) features, /**< The opponent defender's state at the start of the period. */
  (DefenderAction::Action)(DefenderAction::stand) action, /**< Its action in the period, as our action. */
  (unsigned)(0) start, /**< When the period began (ms). */
  (unsigned)(0) end, /**< When it ended (ms). */
  (Vector2f)(Vector2f::Zero()) velocity, /**< Its estimated velocity in the period (own field frame, mm/s). */
  (float)(0.f) distance, /**< The mean distance from the observing robot to it in the period (mm). */
  (float)(0.f) identified, /**< The share of the observations used in which the identification rule itself pointed at it. */
});

STREAMABLE(DefenderDemonstrations,
{,
  (bool)(false) observing, /**< Whether an opponent defender is being tracked. */
  (Vector2f)(Vector2f::Zero()) opponentDefender, /**< Where it is (own field frame, mm). */
  (DefenderDemonstration) latest, /**< The newest demonstration. */
  (unsigned)(0) count, /**< The number of demonstrations so far (latest is new when it grows). */
});
