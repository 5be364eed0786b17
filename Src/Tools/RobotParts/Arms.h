/**
 * @file Arms.h
 *
 * This file declares the enumeration of the arms.
 */

#pragma once

#include "Tools/Math/BHMath.h"
#include "Tools/Streams/Enum.h"

namespace Arms
{
  ENUM(Arm,
  {,
    left,
    right,
  });

  /** The set of both arms (as a bit set of Arm). */
  static const unsigned bothArmsEnumSet = bit(left) | bit(right);
}
