/**
 * @file Pose3fTest.cpp
 *
 * Tests of RotationMatrix and Pose3f.
 */

#include "Tools/Math/Pose3f.h"
#include <gtest/gtest.h>

namespace
{
  void expectVectorNear(const Vector3f& actual, const Vector3f& expected, float tolerance = 1e-5f)
  {
    EXPECT_NEAR(actual.x(), expected.x(), tolerance);
    EXPECT_NEAR(actual.y(), expected.y(), tolerance);
    EXPECT_NEAR(actual.z(), expected.z(), tolerance);
  }
}

TEST(Pose3fTest, ElementaryRotations)
{
  expectVectorNear(RotationMatrix::aroundZ(pi_2) * Vector3f(1.f, 0.f, 0.f), Vector3f(0.f, 1.f, 0.f));
  expectVectorNear(RotationMatrix::aroundX(pi_2) * Vector3f(0.f, 1.f, 0.f), Vector3f(0.f, 0.f, 1.f));
  expectVectorNear(RotationMatrix::aroundY(pi_2) * Vector3f(0.f, 0.f, 1.f), Vector3f(1.f, 0.f, 0.f));
  EXPECT_TRUE(RotationMatrix().isIdentity());
}

TEST(Pose3fTest, AnglesOfElementaryRotations)
{
  for(const float a : {-2.5f, -1.f, 0.f, 0.3f, 1.5f, 3.f})
  {
    EXPECT_NEAR(RotationMatrix::aroundX(a).getXAngle(), a, 1e-5f);
    EXPECT_NEAR(RotationMatrix::aroundY(a).getYAngle(), a, 1e-5f);
    EXPECT_NEAR(RotationMatrix::aroundZ(a).getZAngle(), a, 1e-5f);
  }
  RotationMatrix r;
  r.rotateZ(0.4f).rotateZ(0.2f);
  EXPECT_NEAR(r.getZAngle(), 0.6f, 1e-5f);
}

TEST(Pose3fTest, InverseOfRotationIsTranspose)
{
  const RotationMatrix r = RotationMatrix::fromEulerAngles(0.1f, -0.2f, 0.3f);
  EXPECT_TRUE((r * r.inverse()).isIdentity(1e-5f));
  RotationMatrix s = r;
  s.invert();
  EXPECT_TRUE(s.isApprox(r.transpose()));
}

TEST(Pose3fTest, PoseTransformsAndInverts)
{
  Pose3f p(RotationMatrix::aroundZ(pi_2), Vector3f(1.f, 2.f, 3.f));
  expectVectorNear(p * Vector3f(1.f, 0.f, 0.f), Vector3f(1.f, 3.f, 3.f));
  const Pose3f identity = p * p.inverse();
  EXPECT_TRUE(identity.rotation.isIdentity(1e-5f));
  expectVectorNear(identity.translation, Vector3f::Zero());
  const Vector3f v(4.f, -5.f, 6.f);
  expectVectorNear(p.inverse() * (p * v), v);

  p.translate(1.f, 0.f, 0.f);
  expectVectorNear(p.translation, Vector3f(1.f, 3.f, 3.f));
  p.rotateZ(-pi_2);
  expectVectorNear(p * Vector3f(1.f, 0.f, 0.f), Vector3f(2.f, 3.f, 3.f));
  EXPECT_EQ(Pose3f(1.f, 2.f, 3.f), Pose3f(Vector3f(1.f, 2.f, 3.f)));
}
