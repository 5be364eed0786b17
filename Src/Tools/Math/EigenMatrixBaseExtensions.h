/**
 * @file Tools/Math/EigenMatrixBaseExtensions.h
 *
 * Methods added to Eigen::MatrixBase through EIGEN_MATRIXBASE_PLUGIN. This fragment is included
 * inside the body of that class template (once, by Eigen's guarded MatrixBase.h), so it has no
 * include guard and must not be included anywhere else; include "Tools/Math/Eigen.h" instead.
 * Methods that only make sense for 2-vectors fail to compile for other shapes.
 */

/**
 * Scales this vector to a given length. A vector shorter than 1e-9 is left unchanged.
 * (The parameterless normalize() of Eigen still scales to length 1.)
 * @param l The new length.
 * @return This vector.
 */
inline Derived& normalize(const RealScalar l)
{
  const RealScalar length = norm();
  if(length > RealScalar(1e-9))
    derived() *= l / length;
  return derived();
}

/**
 * A copy of this vector scaled to a given length (unchanged if shorter than 1e-9).
 * @param l The length of the result.
 */
inline PlainObject normalized(const RealScalar l) const
{
  PlainObject result(derived());
  result.normalize(l);
  return result;
}

/**
 * Negates both coordinates of this 2-vector, i.e. mirrors it through the origin.
 * @return This vector.
 */
inline Derived& mirror()
{
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 2);
  derived().x() = -derived().x();
  derived().y() = -derived().y();
  return derived();
}

/**
 * Rotates this 2-vector by 90 degrees counterclockwise: (x, y) becomes (-y, x).
 * @return This vector.
 */
inline Derived& rotateLeft()
{
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 2);
  const Scalar oldX = derived().x();
  derived().x() = -derived().y();
  derived().y() = oldX;
  return derived();
}

/**
 * Rotates this 2-vector by 90 degrees clockwise: (x, y) becomes (y, -x).
 * @return This vector.
 */
inline Derived& rotateRight()
{
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 2);
  const Scalar oldX = derived().x();
  derived().x() = derived().y();
  derived().y() = -oldX;
  return derived();
}

/**
 * Rotates this 2-vector counterclockwise (computed in float).
 * @param alpha The angle in radians.
 * @return This vector.
 */
inline Derived& rotate(const float alpha)
{
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 2);
  const float c = std::cos(alpha);
  const float s = std::sin(alpha);
  const float x = static_cast<float>(derived().x());
  const float y = static_cast<float>(derived().y());
  derived().x() = static_cast<Scalar>(c * x - s * y);
  derived().y() = static_cast<Scalar>(s * x + c * y);
  return derived();
}

/**
 * A copy of this 2-vector rotated counterclockwise.
 * @param alpha The angle in radians.
 */
inline PlainObject rotated(const float alpha) const
{
  PlainObject result(derived());
  result.rotate(alpha);
  return result;
}

/**
 * The direction of this 2-vector.
 * @return atan2(y, x), in [-pi, pi].
 */
inline RealScalar angle() const
{
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 2);
  return static_cast<RealScalar>(std::atan2(static_cast<RealScalar>(derived().y()), static_cast<RealScalar>(derived().x())));
}

/**
 * The unsigned angle between this vector and another one.
 * @param other The other vector.
 * @return The angle in [0, pi]; 0 if one of the vectors has length 0.
 */
template<typename OtherDerived>
inline RealScalar angleTo(const MatrixBase<OtherDerived>& other) const
{
  EIGEN_STATIC_ASSERT_VECTOR_ONLY(Derived);
  const RealScalar normProduct = derived().norm() * other.norm();
  if(normProduct == RealScalar(0))
    return RealScalar(0);
  const RealScalar cosine = static_cast<RealScalar>(derived().dot(other)) / normProduct;
  // Rounding may push the cosine slightly outside [-1, 1].
  if(cosine >= RealScalar(1))
    return RealScalar(0);
  if(cosine <= RealScalar(-1))
    return static_cast<RealScalar>(3.14159265358979323846);
  return static_cast<RealScalar>(std::acos(cosine));
}
