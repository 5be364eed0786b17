/**
 * @file Tools/Range.h
 *
 * Declares the class template Range, an interval [min, max], and the aliases Rangef, Rangei,
 * Rangea and Rangeuc. A range is streamed as the record {min; max;}.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Streams/Streamable.h"
#include <algorithm>
#include <limits>
#include <type_traits>

/**
 * An interval [min, max]. Most functions assume min <= max; isInside also accepts circular ranges
 * (max < min), which then contain everything outside (max, min).
 */
template<typename T>
struct Range : public Streamable
{
  /** An empty range (min is the largest and max the lowest value), so that add() starts from scratch. */
  constexpr Range() : min(std::numeric_limits<T>::max()), max(std::numeric_limits<T>::lowest()) {}

  /**
   * A range of size 0.
   * @param minmax Both ends of the range.
   */
  constexpr Range(T minmax) : min(minmax), max(minmax) {}

  /**
   * A range between two values.
   * @param min The lower end.
   * @param max The upper end.
   */
  constexpr Range(T min, T max) : min(min), max(max) {}

  /** The range [0, 1]. */
  static Range<T> ZeroOneRange() { return Range<T>(T(0), T(1)); }

  /** The range [-1, 1]. */
  static Range<T> OneRange() { return Range<T>(T(-1), T(1)); }

  /**
   * Enlarges this range so that it contains a value.
   * @param t The value.
   * @return This range.
   */
  Range<T>& add(T t)
  {
    if(t < min)
      min = t;
    if(t > max)
      max = t;
    return *this;
  }

  /**
   * Enlarges this range so that it contains another one.
   * @param r The other range.
   * @return This range.
   */
  Range<T>& add(const Range<T>& r)
  {
    add(r.min);
    return add(r.max);
  }

  /**
   * Whether a value lies within [min, max] (both inclusive). For a circular range (max < min),
   * whether it is at least min or at most max.
   */
  constexpr bool isInside(T t) const { return min <= max ? t >= min && t <= max : t >= min || t <= max; }

  /**
   * Limits a value to this range (not for circular ranges).
   * @param t The value.
   * @return min if t < min, max if t > max, t otherwise.
   */
  constexpr T limit(T t) const { return t < min ? min : t > max ? max
                                                                : t; }

  /** Limits both ends of another range to this range. */
  Range<T> limit(const Range<T>& r) const { return Range<T>(limit(r.min), limit(r.max)); }

  /** The same as limit(t). */
  constexpr T clamped(T t) const { return limit(t); }

  /**
   * Limits a value to this range in place.
   * @param t The value.
   * @return t.
   */
  T& clamp(T& t) const
  {
    t = limit(t);
    return t;
  }

  /** Limits every coefficient of an Eigen object to this range in place. */
  template<typename Derived>
  Derived& clamp(Eigen::DenseBase<Derived>& mat) const
  {
    static_assert(std::is_same<typename Derived::Scalar, T>::value, "The matrix must have the scalar type of the range.");
    mat.derived() = mat.derived().unaryExpr([this](T value) { return limit(value); });
    return mat.derived();
  }

  /** A copy of an Eigen object with every coefficient limited to this range. */
  template<typename Derived>
  typename Derived::PlainObject clamped(const Eigen::DenseBase<Derived>& mat) const
  {
    static_assert(std::is_same<typename Derived::Scalar, T>::value, "The matrix must have the scalar type of the range.");
    return mat.derived().unaryExpr([this](T value) { return limit(value); });
  }

  /**
   * Maps a value linearly from another range to this one and limits the result to this range.
   * @param t The value.
   * @param tRange The range t belongs to (must not have size 0).
   */
  T scale(T t, const Range<T>& tRange) const
  {
    return limit(static_cast<T>((t - tRange.min) / (tRange.max - tRange.min) * (max - min) + min));
  }

  /** max - min. */
  constexpr T getSize() const { return static_cast<T>(max - min); }

  /** (min + max) / 2. */
  constexpr T getCenter() const { return static_cast<T>((max + min) / 2); }

  /** The size of the intersection with another range, 0 if they do not overlap. */
  constexpr T intersectionSizeWith(const Range<T>& r) const
  {
    const T low = min > r.min ? min : r.min;
    const T high = max < r.max ? max : r.max;
    return high > low ? static_cast<T>(high - low) : T(0);
  }

  /** @name The 13 relations of Allen's interval algebra (and equality) */
  ///@{
  constexpr bool operator==(const Range<T>& r) const { return min == r.min && max == r.max; }
  constexpr bool operator!=(const Range<T>& r) const { return !(*this == r); }
  constexpr bool operator<(const Range<T>& r) const { return max < r.min; }
  constexpr bool operator>(const Range<T>& r) const { return min > r.max; }
  constexpr bool meets(const Range<T>& r) const { return max == r.min; }
  constexpr bool metBy(const Range<T>& r) const { return min == r.max; }
  constexpr bool overlaps(const Range<T>& r) const { return min < r.min && max < r.max && max > r.min; }
  constexpr bool overlappedBy(const Range<T>& r) const { return min > r.min && max > r.max && min < r.max; }
  constexpr bool starts(const Range<T>& r) const { return min == r.min && max < r.max; }
  constexpr bool startedBy(const Range<T>& r) const { return min == r.min && max > r.max; }
  constexpr bool finishes(const Range<T>& r) const { return max == r.max && min > r.min; }
  constexpr bool finishedBy(const Range<T>& r) const { return max == r.max && min < r.min; }
  constexpr bool during(const Range<T>& r) const { return min > r.min && max < r.max; }
  constexpr bool contains(const Range<T>& r) const { return min < r.min && max > r.max; }
  ///@}

  void serialize(In* in, Out* out) override;

  T min; /**< The lower end of the range. */
  T max; /**< The upper end of the range. */
};

using Rangea = Range<Angle>;
using Rangef = Range<float>;
using Rangei = Range<int>;
using Rangeuc = Range<unsigned char>;

// Below the class so that InOut.h may itself use Range.
#include "Tools/Streams/InOut.h"

template<typename T>
void Range<T>::serialize(In* in, Out* out)
{
  Streaming::streamIt(in, out, "min", min);
  Streaming::streamIt(in, out, "max", max);
}
