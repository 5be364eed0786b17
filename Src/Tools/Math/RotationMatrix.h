/**
 * @file Tools/Math/RotationMatrix.h
 *
 * Declares RotationMatrix, a 3x3 float rotation matrix with helpers for elementary rotations.
 * A light version: no streaming and no angle-axis packing.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include <cmath>

/** An orthonormal 3x3 matrix that represents a rotation. */
class RotationMatrix : public Matrix3f
{
public:
  RotationMatrix() : Matrix3f(Matrix3f::Identity()) {}
  RotationMatrix(const Matrix3f& other) : Matrix3f(other) {}
  RotationMatrix(const AngleAxisf& angleAxis) : Matrix3f(angleAxis.toRotationMatrix()) {}
  RotationMatrix(const Quaternionf& quat) : Matrix3f(quat.toRotationMatrix()) {}

  RotationMatrix& operator=(const Matrix3f& other)
  {
    Matrix3f::operator=(other);
    return *this;
  }

  RotationMatrix& operator=(const AngleAxisf& angleAxis)
  {
    Matrix3f::operator=(angleAxis.toRotationMatrix());
    return *this;
  }

  RotationMatrix& operator=(const Quaternionf& quat)
  {
    Matrix3f::operator=(quat.toRotationMatrix());
    return *this;
  }

  /** Rotates a vector. */
  Vector3f operator*(const Vector3f& vector) const
  {
    return Matrix3f::operator*(vector);
  }

  /** This rotation followed (in the rotated frame) by another one. */
  RotationMatrix operator*(const RotationMatrix& other) const
  {
    return RotationMatrix(Matrix3f(Matrix3f::operator*(other)));
  }

  RotationMatrix& operator*=(const RotationMatrix& rot)
  {
    Matrix3f::operator*=(rot);
    return *this;
  }

  RotationMatrix& operator*=(const AngleAxisf& rot)
  {
    Matrix3f::operator*=(rot.toRotationMatrix());
    return *this;
  }

  RotationMatrix& operator*=(const Quaternionf& rot)
  {
    Matrix3f::operator*=(rot.toRotationMatrix());
    return *this;
  }

  /** Inverts this rotation (i.e. transposes it). */
  RotationMatrix& invert()
  {
    transposeInPlace();
    return *this;
  }

  /** The inverse rotation, i.e. the transposed matrix. */
  RotationMatrix inverse() const
  {
    return RotationMatrix(Matrix3f(transpose()));
  }

  /** Removes numerical drift by converting to a unit quaternion and back. */
  void normalize()
  {
    *this = Quaternionf(*this).normalized();
  }

  RotationMatrix normalized() const
  {
    return RotationMatrix(Quaternionf(*this).normalized());
  }

  AngleAxisf getAngleAxis() const
  {
    return AngleAxisf(*this);
  }

  /** Rotates this matrix around its own x axis (post-multiplication with aroundX(angle)). */
  RotationMatrix& rotateX(const float angle) { return *this *= aroundX(angle); }
  RotationMatrix& rotateY(const float angle) { return *this *= aroundY(angle); }
  RotationMatrix& rotateZ(const float angle) { return *this *= aroundZ(angle); }

  /** The rotation around the x axis, as seen when looking at the y-z components. */
  float getXAngle() const
  {
    const Matrix3f& m = *this;
    return std::atan2(-m(1, 2), m(2, 2));
  }

  /** The rotation around the y axis, as seen when looking at the x-z components. */
  float getYAngle() const
  {
    const Matrix3f& m = *this;
    return std::atan2(-m(2, 0), m(0, 0));
  }

  /** The rotation around the z axis, i.e. the heading of the rotated x axis. */
  float getZAngle() const
  {
    const Matrix3f& m = *this;
    return std::atan2(m(1, 0), m(0, 0));
  }

  static RotationMatrix aroundX(const float angle)
  {
    const float c = std::cos(angle);
    const float s = std::sin(angle);
    Matrix3f m;
    m << 1.f, 0.f, 0.f,
      0.f, c, -s,
      0.f, s, c;
    return RotationMatrix(m);
  }

  static RotationMatrix aroundY(const float angle)
  {
    const float c = std::cos(angle);
    const float s = std::sin(angle);
    Matrix3f m;
    m << c, 0.f, s,
      0.f, 1.f, 0.f,
      -s, 0.f, c;
    return RotationMatrix(m);
  }

  static RotationMatrix aroundZ(const float angle)
  {
    const float c = std::cos(angle);
    const float s = std::sin(angle);
    Matrix3f m;
    m << c, -s, 0.f,
      s, c, 0.f,
      0.f, 0.f, 1.f;
    return RotationMatrix(m);
  }

  /** aroundZ(z) * aroundY(y) * aroundX(x). */
  static RotationMatrix fromEulerAngles(const float x, const float y, const float z)
  {
    return aroundZ(z) * aroundY(y) * aroundX(x);
  }

  static RotationMatrix fromEulerAngles(const Vector3f& rotation)
  {
    return fromEulerAngles(rotation.x(), rotation.y(), rotation.z());
  }
};
