/**
 * @file Interception.h
 *
 * This file declares the enumeration of the ways to intercept a rolling ball.
 */

#pragma once

#include "Tools/Streams/Enum.h"

namespace Interception
{
  ENUM(Method,
  {,
    stand, /**< Stay standing. */
    genuflectFromSitting, /**< Genuflect from a sitting position. */
    genuflectStandDefender, /**< The defender's genuflect. */
    genuflectStand, /**< Genuflect from standing. */
    jumpLeft, /**< Dive to the left (right is mirrored). */
    jumpRight, /**< Dive to the right. */
    walk, /**< Walk into the path of the ball. */
  });
}
