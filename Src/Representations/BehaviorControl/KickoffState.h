/**
 * @file KickoffState.h
 *
 * This file declares a representation of the restrictions during a kick-off.
 */

#pragma once

#include "Tools/Streams/AutoStreamable.h"

STREAMABLE(KickoffState,
{,
  (bool)(true) allowedToScore, /**< Whether a goal would count. */
  (bool)(true) allowedToEnterCenterCircle, /**< Whether the robot may enter the center circle. */
});
