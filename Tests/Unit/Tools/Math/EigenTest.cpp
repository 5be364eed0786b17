/**
 * @file EigenTest.cpp
 *
 * Tests of the Eigen aliases and of the host's Eigen plugin methods.
 */

#include "Tools/Math/Eigen.h"
#include <gtest/gtest.h>
#include <type_traits>

static_assert(std::is_same<Vector2f, Eigen::Matrix<float, 2, 1>>::value, "Vector2f");
static_assert(std::is_same<Vector2i, Eigen::Matrix<int, 2, 1>>::value, "Vector2i");
static_assert(std::is_same<Vector3f, Eigen::Matrix<float, 3, 1>>::value, "Vector3f");
static_assert(std::is_same<Matrix2f, Eigen::Matrix<float, 2, 2>>::value, "Matrix2f");
static_assert(std::is_same<Matrix3f, Eigen::Matrix<float, 3, 3>>::value, "Matrix3f");
static_assert(std::is_same<Array2f, Eigen::Array<float, 2, 1>>::value, "Array2f");
static_assert(std::is_same<Vector2a, Eigen::Matrix<Angle, 2, 1>>::value, "Vector2a");
static_assert(std::is_same<Vector2uc, Eigen::Matrix<unsigned char, 2, 1>>::value, "Vector2uc");
static_assert(std::is_same<RowVector2f, Eigen::Matrix<float, 1, 2>>::value, "RowVector2f");
static_assert(std::is_same<Vectorf<5>, Vector5f>::value, "Vectorf");
static_assert(std::is_same<Matrixf<2, 3>, Matrix2x3f>::value, "Matrixf");

TEST(EigenTest, RotateLeftAndRight)
{
  Vector2f v(1.f, 0.f);
  v.rotateLeft();
  EXPECT_EQ(v, Vector2f(0.f, 1.f));
  v.rotateLeft();
  EXPECT_EQ(v, Vector2f(-1.f, 0.f));
  EXPECT_EQ(Vector2f(3.f, 4.f).rotateRight(), Vector2f(4.f, -3.f));
  EXPECT_EQ(Vector2f(3.f, 4.f).rotateLeft(), Vector2f(-4.f, 3.f));
  Vector2i i(2, 5);
  EXPECT_EQ(i.rotateLeft().rotateRight(), Vector2i(2, 5));
}

TEST(EigenTest, MirrorNegatesInPlace)
{
  Vector2f v(1.f, -2.f);
  Vector2f& result = v.mirror();
  EXPECT_EQ(&result, &v);
  EXPECT_EQ(v, Vector2f(-1.f, 2.f));
}

TEST(EigenTest, RotateAndRotated)
{
  Vector2f v(2.f, 0.f);
  v.rotate(pi_2);
  EXPECT_NEAR(v.x(), 0.f, 1e-6f);
  EXPECT_NEAR(v.y(), 2.f, 1e-6f);

  const Vector2f w(1.f, 1.f);
  const Vector2f r = w.rotated(-pi_4);
  EXPECT_NEAR(r.x(), std::sqrt(2.f), 1e-6f);
  EXPECT_NEAR(r.y(), 0.f, 1e-6f);
  EXPECT_EQ(w, Vector2f(1.f, 1.f));

  const Vector2f expr = (w + w).rotated(pi);
  EXPECT_NEAR(expr.x(), -2.f, 1e-6f);
  EXPECT_NEAR(expr.y(), -2.f, 1e-6f);
}

TEST(EigenTest, Angle)
{
  EXPECT_FLOAT_EQ(Vector2f(1.f, 0.f).angle(), 0.f);
  EXPECT_FLOAT_EQ(Vector2f(0.f, 3.f).angle(), pi_2);
  EXPECT_FLOAT_EQ(Vector2f(-1.f, 0.f).angle(), pi);
  EXPECT_FLOAT_EQ(Vector2f(0.f, -1.f).angle(), -pi_2);
  EXPECT_FLOAT_EQ(Vector2f(-1.f, -1.f).angle(), -pi3_4);
  EXPECT_DOUBLE_EQ(Vector2d(1.0, 1.0).angle(), std::atan2(1.0, 1.0));
}

TEST(EigenTest, AngleToIsUnsignedAndBounded)
{
  EXPECT_FLOAT_EQ(Vector2f(1.f, 0.f).angleTo(Vector2f(0.f, 1.f)), pi_2);
  EXPECT_FLOAT_EQ(Vector2f(1.f, 0.f).angleTo(Vector2f(0.f, -1.f)), pi_2);
  EXPECT_FLOAT_EQ(Vector2f(1.f, 0.f).angleTo(Vector2f(-1.f, 0.f)), pi);
  EXPECT_FLOAT_EQ(Vector2f(2.f, 2.f).angleTo(Vector2f(5.f, 5.f)), 0.f);
  EXPECT_FLOAT_EQ(Vector2f(1.f, 0.f).angleTo(Vector2f(-3.f, 3.f)), pi3_4);
  EXPECT_FLOAT_EQ(Vector2f(1.f, 0.f).angleTo(Vector2f(0.f, 0.f)), 0.f);
  EXPECT_FLOAT_EQ(Vector3f(1.f, 0.f, 0.f).angleTo(Vector3f(0.f, 0.f, 1.f)), pi_2);
  const Vector2f a(1.f, 0.f);
  const Vector2f b(0.f, 1.f);
  EXPECT_FLOAT_EQ(a.angleTo(b - a), pi3_4);
}

TEST(EigenTest, NormalizeToLength)
{
  Vector2f v(3.f, 4.f);
  Vector2f& result = v.normalize(10.f);
  EXPECT_EQ(&result, &v);
  EXPECT_FLOAT_EQ(v.x(), 6.f);
  EXPECT_FLOAT_EQ(v.y(), 8.f);

  const Vector2f w(0.f, -2.f);
  const Vector2f n = w.normalized(5.f);
  EXPECT_FLOAT_EQ(n.norm(), 5.f);
  EXPECT_FLOAT_EQ(n.y(), -5.f);
  EXPECT_EQ(w, Vector2f(0.f, -2.f));

  Vector2f zero = Vector2f::Zero();
  zero.normalize(3.f);
  EXPECT_EQ(zero, Vector2f::Zero());

  Vector3f v3(0.f, 0.f, 2.f);
  v3.normalize(0.5f);
  EXPECT_FLOAT_EQ(v3.z(), 0.5f);
}

TEST(EigenTest, EigensOwnNormalizeStillWorks)
{
  Vector2f v(3.f, 4.f);
  v.normalize();
  EXPECT_FLOAT_EQ(v.norm(), 1.f);
  EXPECT_FLOAT_EQ(Vector2f(0.f, 7.f).normalized().y(), 1.f);
}

TEST(EigenTest, Polar)
{
  const Vector2f v = Vector2f::polar(2.f, pi_2);
  EXPECT_NEAR(v.x(), 0.f, 1e-6f);
  EXPECT_NEAR(v.y(), 2.f, 1e-6f);
  const Vector2f w = Vector2f::polar(1000.f, 45_deg);
  EXPECT_FLOAT_EQ(w.x(), 1000.f / std::sqrt(2.f));
  EXPECT_FLOAT_EQ(w.y(), 1000.f / std::sqrt(2.f));
  EXPECT_FLOAT_EQ(Vector2f::polar(3.f, 1.f).norm(), 3.f);
  EXPECT_FLOAT_EQ(Vector2f::polar(3.f, 1.f).angle(), 1.f);
  const Vector2d d = Vector2d::polar(1.0, pi);
  EXPECT_NEAR(d.x(), -1.0, 1e-6);
}

TEST(EigenTest, AngleVectors)
{
  Vector2a a(Angle(1.f), 2_deg);
  a += Vector2a(Angle(1.f), Angle(0.f));
  EXPECT_FLOAT_EQ(a.x(), 2.f);
  EXPECT_FLOAT_EQ(a.y(), 2_deg);
  const Vector2a zero = Vector2a::Zero();
  EXPECT_EQ(zero.x(), 0.f);
}
