/**
 * @file Tools/BehaviorControl/ClippedParameter.h
 *
 * How the plugin's modules and cards treat a parameter outside its range. B-Human's loaders do
 * not check ranges, so each checks its own when it is constructed: it reports the value through
 * OUTPUT_ERROR and goes on with the value clipped into the range.
 *
 * @author mcsda
 */

#pragma once

#include "Tools/Debugging/Debugging.h"
#include <algorithm>
#include <limits>

namespace ClippedParameter
{
  /**
   * Clips the value into [min, max] and, if it was outside, reports
   * "OWNER: NAME = VALUE must be >= MIN UNIT; using CLIPPED" (or "must be within [MIN, MAX] UNIT").
   * @param max No upper bound if left out.
   */
  template<typename T>
  void clip(const char* owner, const char* name, T& value, const char* unit, T min, T max = std::numeric_limits<T>::max())
  {
    if(value >= min && value <= max)
      return;
    const T clipped = std::clamp(value, min, max);
    if(max == std::numeric_limits<T>::max())
      OUTPUT_ERROR(owner << ": " << name << " = " << value << " must be >= " << min << unit << "; using " << clipped);
    else
      OUTPUT_ERROR(owner << ": " << name << " = " << value << " must be within [" << min << ", " << max << "]" << unit << "; using " << clipped);
    value = clipped;
  }
}
