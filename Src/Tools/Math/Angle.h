/**
 * @file Tools/Math/Angle.h
 *
 * Declares the class Angle, a float in radians that converts implicitly to and from float,
 * together with degree conversions, normalisation and the literals _deg and _rad.
 */

#pragma once

#include "Tools/Math/Constants.h"
#include <cmath>
#include <limits>

/**
 * Converts an angle from radians to degrees.
 * @param angle The angle in radians.
 * @return The angle in degrees (of the same type).
 */
template<typename V>
constexpr V toDegrees(V angle) { return angle * V(180.f / pi); }

/** An angle in radians. Behaves like a float wherever a float is expected. */
class Angle
{
public:
  constexpr Angle() = default;
  constexpr Angle(float angle) : value(angle) {}

  operator float&() { return value; }
  constexpr operator const float&() const { return value; }

  constexpr Angle operator-() const { return Angle(-value); }
  Angle& operator+=(float angle)
  {
    value += angle;
    return *this;
  }
  Angle& operator-=(float angle)
  {
    value -= angle;
    return *this;
  }
  Angle& operator*=(float angle)
  {
    value *= angle;
    return *this;
  }
  Angle& operator/=(float angle)
  {
    value /= angle;
    return *this;
  }

  /**
   * Normalises this angle to [-pi, pi).
   * @return This angle.
   */
  Angle& normalize()
  {
    value = normalize(value);
    return *this;
  }

  /**
   * Normalises an angle to [-pi, pi).
   * @param data The angle in radians (float, double or Angle).
   * @return The normalised angle.
   */
  template<typename V>
  static V normalize(V data);

  /**
   * The absolute difference between this angle and another one, taking the wrap-around into account.
   * @param b The other angle.
   * @return A value in [0, pi].
   */
  Angle diffAbs(Angle b) const { return std::abs(normalize(value - b.value)); }

  static constexpr Angle fromDegrees(float degrees) { return Angle((degrees / 180.f) * pi); }
  static constexpr Angle fromDegrees(int degrees) { return fromDegrees(static_cast<float>(degrees)); }

  /** This angle in degrees. */
  constexpr float toDegrees() const { return (value / pi) * 180.f; }

private:
  float value = 0.f; /**< The angle in radians. */
};

template<typename V>
V Angle::normalize(V data)
{
  const V lower = -V(pi);
  const V upper = V(pi);
  if(data >= lower && data < upper)
    return data;

  // fmod keeps the sign of data and is exact, so the result lies in (-2pi, 2pi).
  V result = V(std::fmod(data, V(pi2)));
  if(result >= upper)
    result = V(result - V(pi2));
  else if(result < lower)
    result = V(result + V(pi2));
  // Rounding of the addition above may land exactly on pi.
  if(result >= upper)
    result = lower;
  return result;
}

constexpr Angle operator""_deg(unsigned long long angle)
{
  return Angle::fromDegrees(static_cast<float>(angle));
}

constexpr Angle operator""_deg(long double angle)
{
  return Angle::fromDegrees(static_cast<float>(angle));
}

constexpr Angle operator""_rad(unsigned long long angle)
{
  return Angle(static_cast<float>(angle));
}

constexpr Angle operator""_rad(long double angle)
{
  return Angle(static_cast<float>(angle));
}

namespace std
{
  /** The limits of float, as Angle (so that e.g. an empty Rangea really is empty). */
  template<> struct numeric_limits<Angle> : public numeric_limits<float>
  {
    static constexpr Angle min() noexcept { return numeric_limits<float>::min(); }
    static constexpr Angle max() noexcept { return numeric_limits<float>::max(); }
    static constexpr Angle lowest() noexcept { return numeric_limits<float>::lowest(); }
    static constexpr Angle epsilon() noexcept { return numeric_limits<float>::epsilon(); }
    static constexpr Angle round_error() noexcept { return numeric_limits<float>::round_error(); }
    static constexpr Angle infinity() noexcept { return numeric_limits<float>::infinity(); }
    static constexpr Angle quiet_NaN() noexcept { return numeric_limits<float>::quiet_NaN(); }
    static constexpr Angle signaling_NaN() noexcept { return numeric_limits<float>::signaling_NaN(); }
    static constexpr Angle denorm_min() noexcept { return numeric_limits<float>::denorm_min(); }
  };
}
