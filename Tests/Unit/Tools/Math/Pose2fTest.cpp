/**
 * @file Pose2fTest.cpp
 *
 * Tests of Pose2f: construction, transformation of points, concatenation, difference, inversion,
 * mirroring, random poses and streaming.
 */

#include "Tools/Math/Pose2f.h"
#include "Unit/Tools/Math/MathTestStreams.h"
#include <gtest/gtest.h>
#include <random>
#include <type_traits>

static_assert(std::is_base_of<Streamable, Pose2f>::value, "Pose2f is streamable");

namespace
{
  void expectPoseNear(const Pose2f& actual, const Pose2f& expected, float tolerance = 1e-4f)
  {
    EXPECT_NEAR(Angle::normalize(actual.rotation - expected.rotation), 0.f, tolerance);
    EXPECT_NEAR(actual.translation.x(), expected.translation.x(), tolerance);
    EXPECT_NEAR(actual.translation.y(), expected.translation.y(), tolerance);
  }

  void expectVectorNear(const Vector2f& actual, const Vector2f& expected, float tolerance = 1e-4f)
  {
    EXPECT_NEAR(actual.x(), expected.x(), tolerance);
    EXPECT_NEAR(actual.y(), expected.y(), tolerance);
  }
}

TEST(Pose2fTest, Constructors)
{
  const Pose2f identity;
  EXPECT_EQ(identity.rotation, 0.f);
  EXPECT_EQ(identity.translation, Vector2f::Zero());

  EXPECT_EQ(Pose2f(1.f, 2.f).translation, Vector2f(1.f, 2.f));
  EXPECT_EQ(Pose2f(1.f, 2.f).rotation, 0.f);
  EXPECT_EQ(Pose2f(Vector2f(3.f, 4.f)).translation, Vector2f(3.f, 4.f));
  EXPECT_EQ(Pose2f(30_deg).rotation, 30_deg);
  EXPECT_EQ(Pose2f(30_deg).translation, Vector2f::Zero());
  EXPECT_EQ(Pose2f(30_deg, Vector2f(1.f, 2.f)), Pose2f(30_deg, 1.f, 2.f));
  const Pose2f p(0.5f, 1.f, 2.f);
  EXPECT_EQ(p.rotation, 0.5f);
  EXPECT_EQ(p.translation, Vector2f(1.f, 2.f));
  const Pose2f copy = p;
  EXPECT_EQ(copy, p);
}

TEST(Pose2fTest, TransformsPoints)
{
  const Pose2f pose(90_deg, 1.f, 2.f);
  expectVectorNear(pose * Vector2f(1.f, 0.f), Vector2f(1.f, 3.f));
  expectVectorNear(pose * Vector2f(0.f, 1.f), Vector2f(0.f, 2.f));
  EXPECT_EQ(Pose2f(3.f, 4.f) * Vector2f(1.f, 1.f), Vector2f(4.f, 5.f));
}

TEST(Pose2fTest, ConcatenationAppliesTheSecondPoseInTheFrameOfTheFirst)
{
  const Pose2f a(90_deg, 1.f, 0.f);
  const Pose2f b(0.f, 1.f, 0.f);
  expectPoseNear(a * b, Pose2f(90_deg, 1.f, 1.f));
  expectPoseNear(a + b, Pose2f(90_deg, 1.f, 1.f));
  expectPoseNear(b * a, Pose2f(90_deg, 2.f, 0.f));

  Pose2f c = a;
  c *= b;
  expectPoseNear(c, a * b);
  Pose2f d = a;
  d += b;
  expectPoseNear(d, a * b);

  const Pose2f p(0.3f, 10.f, -5.f);
  const Pose2f q(-1.2f, 2.f, 7.f);
  const Vector2f v(3.f, -4.f);
  expectVectorNear((p * q) * v, p * (q * v));
}

TEST(Pose2fTest, ConcatenationNormalizesTheRotation)
{
  const Pose2f result = Pose2f(170_deg) * Pose2f(20_deg);
  EXPECT_NEAR(result.rotation, -170_deg, 1e-5f);
  EXPECT_GE(result.rotation, -pi);
  EXPECT_LT(result.rotation, pi);
}

TEST(Pose2fTest, InverseUndoesThePose)
{
  const Pose2f p(0.7f, 100.f, -30.f);
  expectPoseNear(p * p.inverse(), Pose2f());
  expectPoseNear(p.inverse() * p, Pose2f());
  const Vector2f v(12.f, 34.f);
  expectVectorNear(p.inverse() * (p * v), v);

  Pose2f q = p;
  Pose2f& result = q.invert();
  EXPECT_EQ(&result, &q);
  expectPoseNear(q, p.inverse());
  EXPECT_EQ(q.rotation, -0.7f);

  expectPoseNear(Pose2f(90_deg, 1.f, 0.f).inverse(), Pose2f(-90_deg, 0.f, 1.f));
}

TEST(Pose2fTest, DifferenceIsTheInverseOfConcatenation)
{
  const Pose2f a(0.4f, 5.f, 6.f);
  const Pose2f b(-2.f, 1.f, -3.f);
  const Pose2f c = a + b;
  expectPoseNear(c - a, b);
  expectPoseNear(c - a, a.inverse() * c);

  Pose2f d = c;
  Pose2f& result = d -= a;
  EXPECT_EQ(&result, &d);
  expectPoseNear(d, b);

  // The field position (2, 0) seen from a robot at (1, 0) looking along y is straight to its right.
  expectPoseNear(Pose2f(2.f, 0.f) - Pose2f(90_deg, 1.f, 0.f), Pose2f(-90_deg, 0.f, -1.f));
}

TEST(Pose2fTest, UnaryMinusIsTheInverse)
{
  const Pose2f p(2.5f, -7.f, 3.f);
  expectPoseNear(-p, p.inverse());
  EXPECT_GE((-Pose2f(-pi)).rotation, -pi);
  EXPECT_LT((-Pose2f(-pi)).rotation, pi);
}

TEST(Pose2fTest, Comparison)
{
  EXPECT_TRUE(Pose2f(1.f, 2.f, 3.f) == Pose2f(1.f, 2.f, 3.f));
  EXPECT_FALSE(Pose2f(1.f, 2.f, 3.f) != Pose2f(1.f, 2.f, 3.f));
  EXPECT_TRUE(Pose2f(1.f, 2.f, 3.f) != Pose2f(1.f, 2.f, 3.5f));
  EXPECT_TRUE(Pose2f(1.f, 2.f, 3.f) != Pose2f(1.5f, 2.f, 3.f));
}

TEST(Pose2fTest, TranslateMovesAlongTheOwnAxes)
{
  Pose2f p(90_deg, 1.f, 1.f);
  Pose2f& result = p.translate(2.f, 0.f);
  EXPECT_EQ(&result, &p);
  expectPoseNear(p, Pose2f(90_deg, 1.f, 3.f));
  p.translate(Vector2f(0.f, 1.f));
  expectPoseNear(p, Pose2f(90_deg, 0.f, 3.f));
}

TEST(Pose2fTest, RotateDoesNotNormalize)
{
  Pose2f p(170_deg, 1.f, 2.f);
  Pose2f& result = p.rotate(20_deg);
  EXPECT_EQ(&result, &p);
  EXPECT_NEAR(p.rotation, 190_deg, 1e-5f);
  EXPECT_EQ(p.translation, Vector2f(1.f, 2.f));
}

TEST(Pose2fTest, DotMirror)
{
  const Pose2f m = Pose2f(30_deg, 1.f, -2.f).dotMirror();
  EXPECT_NEAR(m.rotation, -150_deg, 1e-5f);
  EXPECT_EQ(m.translation, Vector2f(-1.f, 2.f));
  EXPECT_NEAR(Pose2f(0.f).dotMirror().rotation, -pi, 1e-6f);
}

TEST(Pose2fTest, IsFinite)
{
  EXPECT_TRUE(Pose2f(1.f, 2.f, 3.f).isFinite());
  EXPECT_FALSE(Pose2f(std::numeric_limits<float>::quiet_NaN(), 2.f, 3.f).isFinite());
  EXPECT_FALSE(Pose2f(1.f, std::numeric_limits<float>::infinity(), 3.f).isFinite());
  EXPECT_FALSE(Pose2f(1.f, 2.f, -std::numeric_limits<float>::infinity()).isFinite());
}

TEST(Pose2fTest, RandomWithAGeneratorIsReproducibleAndInRange)
{
  const Rangef angle(-1.f, 1.f);
  const Rangef x(-4500.f, 4500.f);
  const Rangef y(-3000.f, -2000.f);
  std::mt19937 generator1(42);
  std::mt19937 generator2(42);
  for(int i = 0; i < 200; ++i)
  {
    const Pose2f p = Pose2f::random(angle, x, y, generator1);
    EXPECT_EQ(p, Pose2f::random(angle, x, y, generator2));
    EXPECT_TRUE(angle.isInside(p.rotation));
    EXPECT_TRUE(x.isInside(p.translation.x()));
    EXPECT_TRUE(y.isInside(p.translation.y()));
  }
  std::mt19937 generator3(43);
  std::mt19937 generator4(42);
  EXPECT_NE(Pose2f::random(angle, x, y, generator3), Pose2f::random(angle, x, y, generator4));
}

TEST(Pose2fTest, RandomWithRangesOfSizeZero)
{
  std::mt19937 generator(1);
  EXPECT_EQ(Pose2f::random(Rangef(0.5f), Rangef(1.f), Rangef(2.f), generator), Pose2f(0.5f, 1.f, 2.f));
  const Pose2f p = Pose2f::random(Rangef(-pi, pi), Rangef(0.f, 1.f), Rangef(0.f, 1.f));
  EXPECT_TRUE(p.isFinite());
  EXPECT_TRUE(Rangef(0.f, 1.f).isInside(p.translation.x()));
}

TEST(Pose2fTest, StreamsRotationAndTranslation)
{
  Pose2f p(0.5f, 1.f, 2.f);
  MathTest::RecordingOut out;
  out << p;
  EXPECT_EQ(out.text.str(), "{rotation=a0.5;translation={x=1;y=2;};}");

  MathTest::MapIn in;
  in.values = {{"rotation", 0.25}, {"translation.x", -3.0}, {"translation.y", 4.0}};
  Pose2f q;
  in >> q;
  EXPECT_EQ(q, Pose2f(0.25f, -3.f, 4.f));
  EXPECT_TRUE(in.missing.empty());
}
