/**
 * @file Tools/Math/EigenMatrixExtensions.h
 *
 * Static methods added to Eigen::Matrix through EIGEN_MATRIX_PLUGIN. This fragment is included
 * inside the body of that class template (once, by Eigen's guarded Matrix.h), so it has no include
 * guard and must not be included anywhere else; include "Tools/Math/Eigen.h" instead.
 */

/**
 * Creates a 2-vector from polar coordinates, e.g. Vector2f::polar(1000.f, 45_deg).
 * @param length The length of the vector.
 * @param alpha The direction in radians (counterclockwise from the x axis).
 */
static inline Matrix polar(const Scalar length, const float alpha)
{
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Matrix, 2);
  return Matrix(static_cast<Scalar>(length * std::cos(alpha)), static_cast<Scalar>(length * std::sin(alpha)));
}
