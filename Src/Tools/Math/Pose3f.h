/**
 * @file Tools/Math/Pose3f.h
 *
 * Declares Pose3f, a rigid transformation in space (rotation, then translation).
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Math/RotationMatrix.h"

/** A pose in space: a point v relative to it is rotation * v + translation in the parent frame. */
struct Pose3f
{
  Pose3f() = default;
  Pose3f(const RotationMatrix& rotation, const Vector3f& translation) : rotation(rotation), translation(translation) {}
  Pose3f(const RotationMatrix& rotation) : rotation(rotation) {}
  Pose3f(const Vector3f& translation) : translation(translation) {}
  Pose3f(const float x, const float y, const float z) : translation(x, y, z) {}

  bool operator==(const Pose3f& other) const { return translation == other.translation && rotation == other.rotation; }
  bool operator!=(const Pose3f& other) const { return !(*this == other); }

  /** Transforms a point from this pose's coordinate system into the parent one. */
  Vector3f operator*(const Vector3f& vec) const { return rotation * vec + translation; }

  /** Concatenation: first this pose, then other relative to it. */
  Pose3f operator*(const Pose3f& other) const { return Pose3f(rotation * other.rotation, *this * other.translation); }
  Pose3f operator*(const RotationMatrix& rot) const { return Pose3f(rotation * rot, translation); }

  /** This pose moved along its own axes. */
  Pose3f operator+(const Vector3f& trans) const { return Pose3f(rotation, *this * trans); }

  Pose3f& operator*=(const Pose3f& other)
  {
    translation = *this * other.translation;
    rotation *= other.rotation;
    return *this;
  }

  Pose3f& operator*=(const RotationMatrix& rot)
  {
    rotation *= rot;
    return *this;
  }

  Pose3f& operator+=(const Vector3f& trans)
  {
    translation = *this * trans;
    return *this;
  }

  Pose3f& conc(const Pose3f& other) { return *this *= other; }

  Pose3f& translate(const Vector3f& trans) { return *this += trans; }
  Pose3f& translate(const float x, const float y, const float z) { return *this += Vector3f(x, y, z); }
  Pose3f translated(const Vector3f& trans) const { return *this + trans; }
  Pose3f translated(const float x, const float y, const float z) const { return *this + Vector3f(x, y, z); }

  Pose3f& rotate(const RotationMatrix& rot) { return *this *= rot; }
  Pose3f& rotateX(const float angle) { return *this *= RotationMatrix::aroundX(angle); }
  Pose3f& rotateY(const float angle) { return *this *= RotationMatrix::aroundY(angle); }
  Pose3f& rotateZ(const float angle) { return *this *= RotationMatrix::aroundZ(angle); }

  /** Replaces this pose by its inverse. */
  Pose3f& invert()
  {
    rotation.invert();
    translation = rotation * -translation;
    return *this;
  }

  /** The inverse transformation. */
  Pose3f inverse() const { return Pose3f(*this).invert(); }

  RotationMatrix rotation; /**< The orientation. */
  Vector3f translation = Vector3f::Zero(); /**< The position. */
};

/** A rotation applied to a pose from the left. */
inline Pose3f operator*(const RotationMatrix& rotation, const Pose3f& pose)
{
  return Pose3f(rotation * pose.rotation, rotation * pose.translation);
}
