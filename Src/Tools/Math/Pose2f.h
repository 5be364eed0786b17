/**
 * @file Tools/Math/Pose2f.h
 *
 * Declares Pose2f, a rigid transformation in the plane (rotation, then translation), e.g. a robot
 * pose on the field. Streamed as the record {rotation; translation;}.
 */

#pragma once

#include "Tools/Math/Angle.h"
#include "Tools/Math/Eigen.h"
#include "Tools/Range.h"
#include "Tools/Streams/Streamable.h"
#include <cmath>
#include <random>

/** A pose in the plane: a point v relative to it is rotation * v + translation in the parent frame. */
struct Pose2f : public Streamable
{
  Pose2f() = default;
  Pose2f(const Pose2f& other) = default;
  Pose2f(const float x, const float y);
  Pose2f(const Vector2f& translation);
  Pose2f(const Angle rotation);
  Pose2f(const Angle rotation, const Vector2f& translation);
  Pose2f(const Angle rotation, const float x, const float y);
  Pose2f(const float rot, const float x, const float y);

  Pose2f& operator=(const Pose2f& other) = default;

  /**
   * Transforms a point from the coordinate system of this pose into the parent one.
   * @param other The point relative to this pose.
   * @return rotation * other + translation.
   */
  Vector2f operator*(const Vector2f& other) const;

  /** Concatenation: first this pose, then other relative to it. The rotation is normalised. */
  Pose2f operator*(const Pose2f& other) const;
  Pose2f& operator*=(const Pose2f& other);

  /** The same as operator* / operator*=. */
  Pose2f operator+(const Pose2f& other) const;
  Pose2f& operator+=(const Pose2f& other);

  /**
   * The difference of this pose relative to another one: if a + b == c, then c - a == b,
   * i.e. c - a == a.inverse() * c. The rotation is normalised.
   * @param other The pose that becomes the origin.
   * @return This pose.
   */
  Pose2f& operator-=(const Pose2f& other);
  Pose2f operator-(const Pose2f& other) const;

  /** Pose2f() - *this, i.e. the inverse with a normalised rotation. */
  Pose2f operator-() const;

  /** Exact comparison of rotation and translation. */
  bool operator==(const Pose2f& other) const;
  bool operator!=(const Pose2f& other) const;

  /**
   * Moves this pose along its own axes.
   * @param trans The offset relative to this pose.
   * @return This pose.
   */
  Pose2f& translate(const Vector2f& trans);
  Pose2f& translate(const float x, const float y);

  /**
   * Turns this pose (the rotation is not normalised).
   * @param rot The angle to add.
   * @return This pose.
   */
  Pose2f& rotate(const Angle& rot);

  /**
   * Replaces this pose by its inverse (the rotation is negated, not normalised).
   * @return This pose.
   */
  Pose2f& invert();

  /** The inverse transformation, i.e. *this * inverse() is the identity. */
  Pose2f inverse() const;

  /** The pose mirrored through the origin: rotation + pi (normalised) and -translation. */
  Pose2f dotMirror() const;

  /** Whether rotation and translation are finite (neither infinite nor NaN). */
  bool isFinite() const;

  /**
   * A pose with every component drawn uniformly from [min, max) of its range, using a thread-local
   * engine. Use the overload with a generator where results must be reproducible.
   * @param angle The range of the rotation.
   * @param x The range of the x coordinate.
   * @param y The range of the y coordinate.
   */
  static Pose2f random(const Rangef& angle, const Rangef& x, const Rangef& y);

  /**
   * A pose with every component drawn uniformly from [min, max) of its range.
   * The components are drawn in the order rotation, x, y.
   * @param generator A uniform random bit generator, e.g. std::mt19937.
   */
  template<typename Generator>
  static Pose2f random(const Rangef& angle, const Rangef& x, const Rangef& y, Generator& generator);

  void serialize(In* in, Out* out) override;

  Angle rotation = 0.f; /**< The orientation in radians. */
  Vector2f translation = Vector2f::Zero(); /**< The position. */

private:
  /** A value drawn uniformly from [range.min, range.max) (range.min if the range has no size). */
  template<typename Generator>
  static float uniform(const Rangef& range, Generator& generator);
};

inline Pose2f::Pose2f(const float x, const float y) : translation(x, y)
{}

inline Pose2f::Pose2f(const Vector2f& translation) : translation(translation)
{}

inline Pose2f::Pose2f(const Angle rotation) : rotation(rotation)
{}

inline Pose2f::Pose2f(const Angle rotation, const Vector2f& translation) : rotation(rotation), translation(translation)
{}

inline Pose2f::Pose2f(const Angle rotation, const float x, const float y) : rotation(rotation), translation(x, y)
{}

inline Pose2f::Pose2f(const float rot, const float x, const float y) : rotation(rot), translation(x, y)
{}

inline Vector2f Pose2f::operator*(const Vector2f& other) const
{
  const float s = std::sin(rotation);
  const float c = std::cos(rotation);
  return Vector2f(c * other.x() - s * other.y() + translation.x(), s * other.x() + c * other.y() + translation.y());
}

inline Pose2f Pose2f::operator*(const Pose2f& other) const
{
  return Pose2f(*this) *= other;
}

inline Pose2f& Pose2f::operator*=(const Pose2f& other)
{
  translation = *this * other.translation;
  rotation += other.rotation;
  rotation.normalize();
  return *this;
}

inline Pose2f Pose2f::operator+(const Pose2f& other) const
{
  return Pose2f(*this) *= other;
}

inline Pose2f& Pose2f::operator+=(const Pose2f& other)
{
  return *this *= other;
}

inline Pose2f& Pose2f::operator-=(const Pose2f& other)
{
  const Vector2f offset = translation - other.translation;
  const float s = std::sin(other.rotation);
  const float c = std::cos(other.rotation);
  // Rotate the offset by -other.rotation.
  translation = Vector2f(c * offset.x() + s * offset.y(), c * offset.y() - s * offset.x());
  rotation = Angle::normalize(rotation - other.rotation);
  return *this;
}

inline Pose2f Pose2f::operator-(const Pose2f& other) const
{
  return Pose2f(*this) -= other;
}

inline Pose2f Pose2f::operator-() const
{
  return Pose2f() - *this;
}

inline bool Pose2f::operator==(const Pose2f& other) const
{
  return rotation == other.rotation && translation == other.translation;
}

inline bool Pose2f::operator!=(const Pose2f& other) const
{
  return !(*this == other);
}

inline Pose2f& Pose2f::translate(const Vector2f& trans)
{
  translation = *this * trans;
  return *this;
}

inline Pose2f& Pose2f::translate(const float x, const float y)
{
  return translate(Vector2f(x, y));
}

inline Pose2f& Pose2f::rotate(const Angle& rot)
{
  rotation += rot;
  return *this;
}

inline Pose2f& Pose2f::invert()
{
  rotation = -rotation;
  const float s = std::sin(rotation);
  const float c = std::cos(rotation);
  const Vector2f t = -translation;
  translation = Vector2f(c * t.x() - s * t.y(), s * t.x() + c * t.y());
  return *this;
}

inline Pose2f Pose2f::inverse() const
{
  return Pose2f(*this).invert();
}

inline Pose2f Pose2f::dotMirror() const
{
  return Pose2f(Angle::normalize(rotation + pi), -translation);
}

inline bool Pose2f::isFinite() const
{
  return std::isfinite(static_cast<float>(rotation)) && std::isfinite(translation.x()) && std::isfinite(translation.y());
}

inline Pose2f Pose2f::random(const Rangef& angle, const Rangef& x, const Rangef& y)
{
  thread_local std::mt19937 generator;
  return random(angle, x, y, generator);
}

template<typename Generator>
Pose2f Pose2f::random(const Rangef& angle, const Rangef& x, const Rangef& y, Generator& generator)
{
  const float rot = uniform(angle, generator);
  const float posX = uniform(x, generator);
  const float posY = uniform(y, generator);
  return Pose2f(Angle(rot), posX, posY);
}

template<typename Generator>
float Pose2f::uniform(const Rangef& range, Generator& generator)
{
  if(!(range.min < range.max))
    return range.min;
  return std::uniform_real_distribution<float>(range.min, range.max)(generator);
}
