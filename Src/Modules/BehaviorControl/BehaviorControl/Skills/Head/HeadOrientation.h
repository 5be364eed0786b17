/**
 * @file HeadOrientation.h
 *
 * This file declares a pair of head joint angles.
 */

#pragma once

#include "Tools/Streams/AutoStreamable.h"

STREAMABLE(HeadOrientation,
{,
  (Angle)(0) pan, /**< The pan angle (in rad). */
  (Angle)(0) tilt, /**< The tilt angle (in rad). */
});
