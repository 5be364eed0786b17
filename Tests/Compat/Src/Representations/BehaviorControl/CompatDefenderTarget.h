/**
 * @file Representations/BehaviorControl/CompatDefenderTarget.h
 *
 * Compatibility fixture: a representation written only against the B-Human 2021 API
 * (STREAMABLE with an ENUM), the pattern the plugin's representations follow.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/Enum.h"

STREAMABLE(CompatDefenderTarget,
{
  ENUM(BallZone,
  {,
    ownHalf,
    opponentHalf,
  }),

  (Vector2f)(Vector2f::Zero()) position, /**< Where the defender should stand (field coordinates, mm). */
  (BallZone)(ownHalf) ballZone, /**< The half the ball is in. */
});
