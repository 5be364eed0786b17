/**
 * @file Tools/Math/BHMath.h
 *
 * Small, frequently used mathematical helpers: signs, squares, bits, bounds and range mapping.
 */

#pragma once

#include "Tools/Math/Angle.h"
#include <type_traits>

/**
 * The sign of a value.
 * @param x The value.
 * @return -1, 0 or 1.
 */
template<typename T>
constexpr int sgn(const T& x)
{
  if constexpr(std::is_unsigned<T>::value)
    return T(0) < x ? 1 : 0;
  else
    return (T(0) < x) - (x < T(0));
}

/**
 * The sign of a value, treating 0 as positive.
 * @param x The value.
 * @return -1 or 1.
 */
template<typename T>
constexpr int sgnPos(const T& x)
{
  if constexpr(std::is_unsigned<T>::value)
    return 1;
  else
    return x < T(0) ? -1 : 1;
}

/**
 * The sign of a value, treating 0 as negative.
 * @param x The value.
 * @return -1 or 1.
 */
template<typename T>
constexpr int sgnNeg(const T& x)
{
  return x > T(0) ? 1 : -1;
}

/**
 * The square of a value.
 * @param a The value.
 * @return a * a.
 */
template<typename V>
constexpr V sqr(const V& a) { return a * a; }

/**
 * A 32 bit mask with a single bit set.
 * @param t The index of the bit, in [0, 31] (an enum constant also works).
 * @return 1u << t.
 */
template<typename T>
constexpr unsigned bit(T t)
{
  return 1u << static_cast<unsigned>(t);
}

/**
 * Whether a value lies between two bounds (inclusive). The bounds may be given in either order.
 * @param value The value.
 * @param a One bound.
 * @param b The other bound.
 */
template<typename T>
bool between(const T value, const T a, const T b)
{
  return a < b ? value >= a && value <= b : value >= b && value <= a;
}

/**
 * Limits a value to [min, max].
 * @param val The value.
 * @param min The lower bound.
 * @param max The upper bound.
 * @return The limited value.
 */
template<typename T>
T clip(const T val, const T min, const T max)
{
  if(val <= min)
    return min;
  if(val >= max)
    return max;
  return val;
}

/**
 * Maps a value linearly from one range to another. The value is limited to the input range first,
 * the division is computed in float.
 * @param val The value.
 * @param minInput The value that is mapped to minOutput.
 * @param maxInput The value that is mapped to maxOutput.
 * @param minOutput The lower end of the output range.
 * @param maxOutput The upper end of the output range.
 * @return The mapped value.
 */
template<typename T>
T mapToRange(const T val, const T minInput, const T maxInput, const T minOutput, const T maxOutput)
{
  const T limited = clip(val, minInput, maxInput);
  // Multiplying before dividing keeps integer results exact.
  const float offset = static_cast<float>((limited - minInput) * (maxOutput - minOutput)) / static_cast<float>(maxInput - minInput);
  return static_cast<T>(static_cast<float>(minOutput) + offset);
}
