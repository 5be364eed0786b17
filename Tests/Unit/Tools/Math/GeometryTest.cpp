/**
 * @file GeometryTest.cpp
 *
 * Tests of the shapes and functions of the namespace Geometry with hand-computed answers.
 */

#include "Tools/Math/Geometry.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Unit/Tools/Math/MathTestStreams.h"
#include <gtest/gtest.h>
#include <cmath>

namespace
{
  /** The math types as attributes of a STREAMABLE. */
  STREAMABLE(MathAttributes,
  {,
    (Pose2f)(30_deg, 1.f, 2.f) pose,
    (Rangea)(-1.f, 1.f) angles,
    (Geometry::Circle)(Vector2f(3.f, 4.f), 5.f) circle,
    (Geometry::Line) line,
  });

  void expectVectorNear(const Vector2f& actual, const Vector2f& expected, float tolerance = 1e-4f)
  {
    EXPECT_NEAR(actual.x(), expected.x(), tolerance);
    EXPECT_NEAR(actual.y(), expected.y(), tolerance);
  }
}

TEST(GeometryTest, ShapeConstructors)
{
  const Geometry::Circle c(Vector2f(1.f, 2.f), 3.f);
  EXPECT_EQ(c.center, Vector2f(1.f, 2.f));
  EXPECT_EQ(c.radius, 3.f);
  EXPECT_EQ(Geometry::Circle().radius, 0.f);

  const Geometry::Line fromPose(Pose2f(90_deg, 1.f, 2.f), 3.f);
  EXPECT_EQ(fromPose.base, Vector2f(1.f, 2.f));
  expectVectorNear(fromPose.direction, Vector2f(0.f, 3.f));
  expectVectorNear(Geometry::Line(Pose2f(pi)).direction, Vector2f(-1.f, 0.f));

  EXPECT_EQ(Geometry::Line(Vector2i(1, 2), Vector2i(3, 4)).direction, Vector2f(3.f, 4.f));
  EXPECT_EQ(Geometry::Line(Vector2i(1, 2), Vector2f(0.5f, 0.f)).base, Vector2f(1.f, 2.f));
  const Geometry::Line l(1.f, 2.f, 3.f, 4.f);
  EXPECT_EQ(l.base, Vector2f(1.f, 2.f));
  EXPECT_EQ(l.direction, Vector2f(3.f, 4.f));

  Geometry::Line n(Vector2f(0.f, 0.f), Vector2f(3.f, 4.f));
  n.normalizeDirection();
  expectVectorNear(n.direction, Vector2f(0.6f, 0.8f), 1e-6f);
}

TEST(GeometryTest, AngleTo)
{
  EXPECT_NEAR(Geometry::angleTo(Pose2f(90_deg), Vector2f(1.f, 0.f)), -pi_2, 1e-6f);
  EXPECT_NEAR(Geometry::angleTo(Pose2f(0.f, 1.f, 1.f), Vector2f(1.f, 2.f)), pi_2, 1e-6f);
  EXPECT_NEAR(Geometry::angleTo(Pose2f(45_deg, 0.f, 0.f), Vector2f(1.f, 1.f)), 0.f, 1e-6f);
  EXPECT_NEAR(std::abs(Geometry::angleTo(Pose2f(0.f, 2.f, 0.f), Vector2f(0.f, 0.f))), pi, 1e-6f);
}

TEST(GeometryTest, IntersectionOfCircles)
{
  Vector2f p1, p2;
  ASSERT_EQ(Geometry::getIntersectionOfCircles(Geometry::Circle(Vector2f(0.f, 0.f), 5.f), Geometry::Circle(Vector2f(8.f, 0.f), 5.f), p1, p2), 2);
  expectVectorNear(p1, Vector2f(4.f, 3.f));
  expectVectorNear(p2, Vector2f(4.f, -3.f));

  ASSERT_EQ(Geometry::getIntersectionOfCircles(Geometry::Circle(Vector2f(0.f, 0.f), 1.f), Geometry::Circle(Vector2f(2.f, 0.f), 1.f), p1, p2), 1);
  expectVectorNear(p1, Vector2f(1.f, 0.f));
  EXPECT_EQ(p1, p2);

  EXPECT_EQ(Geometry::getIntersectionOfCircles(Geometry::Circle(Vector2f(0.f, 0.f), 1.f), Geometry::Circle(Vector2f(3.f, 0.f), 1.f), p1, p2), 0);
  EXPECT_EQ(Geometry::getIntersectionOfCircles(Geometry::Circle(Vector2f(0.f, 0.f), 5.f), Geometry::Circle(Vector2f(1.f, 0.f), 1.f), p1, p2), 0);
  EXPECT_EQ(Geometry::getIntersectionOfCircles(Geometry::Circle(Vector2f(1.f, 1.f), 2.f), Geometry::Circle(Vector2f(1.f, 1.f), 2.f), p1, p2), 0);
}

TEST(GeometryTest, IntersectionOfLineAndCircle)
{
  const Geometry::Circle circle(Vector2f(0.f, 0.f), 5.f);
  Vector2f first, second;
  ASSERT_EQ(Geometry::getIntersectionOfLineAndCircle(Geometry::Line(Vector2f(-10.f, 0.f), Vector2f(1.f, 0.f)), circle, first, second), 2);
  expectVectorNear(first, Vector2f(5.f, 0.f));
  expectVectorNear(second, Vector2f(-5.f, 0.f));

  // The line is infinite: a base beyond the circle still yields both points.
  ASSERT_EQ(Geometry::getIntersectionOfLineAndCircle(Geometry::Line(Vector2f(3.f, 20.f), Vector2f(0.f, 2.f)), circle, first, second), 2);
  expectVectorNear(first, Vector2f(3.f, 4.f));
  expectVectorNear(second, Vector2f(3.f, -4.f));

  ASSERT_EQ(Geometry::getIntersectionOfLineAndCircle(Geometry::Line(Vector2f(-10.f, 5.f), Vector2f(1.f, 0.f)), circle, first, second), 1);
  expectVectorNear(first, Vector2f(0.f, 5.f));

  EXPECT_EQ(Geometry::getIntersectionOfLineAndCircle(Geometry::Line(Vector2f(-10.f, 6.f), Vector2f(1.f, 0.f)), circle, first, second), 0);
  EXPECT_EQ(Geometry::getIntersectionOfLineAndCircle(Geometry::Line(Vector2f(0.f, 0.f), Vector2f(0.f, 0.f)), circle, first, second), 0);
}

TEST(GeometryTest, CheckIntersectionOfSegments)
{
  EXPECT_TRUE(Geometry::checkIntersectionOfLines(Vector2f(0.f, 0.f), Vector2f(2.f, 2.f), Vector2f(0.f, 2.f), Vector2f(2.f, 0.f)));
  EXPECT_FALSE(Geometry::checkIntersectionOfLines(Vector2f(0.f, 0.f), Vector2f(1.f, 1.f), Vector2f(3.f, 0.f), Vector2f(2.f, 1.f)));
  EXPECT_FALSE(Geometry::checkIntersectionOfLines(Vector2f(0.f, 0.f), Vector2f(2.f, 0.f), Vector2f(0.f, 1.f), Vector2f(2.f, 1.f)));
  // Touching at an end point, or an end point on the other segment, counts.
  EXPECT_TRUE(Geometry::checkIntersectionOfLines(Vector2f(0.f, 0.f), Vector2f(1.f, 0.f), Vector2f(1.f, 0.f), Vector2f(1.f, 5.f)));
  EXPECT_TRUE(Geometry::checkIntersectionOfLines(Vector2f(0.f, 0.f), Vector2f(2.f, 0.f), Vector2f(1.f, 0.f), Vector2f(1.f, 5.f)));
  EXPECT_FALSE(Geometry::checkIntersectionOfLines(Vector2f(0.f, 0.f), Vector2f(2.f, 0.f), Vector2f(1.f, 0.5f), Vector2f(1.f, 5.f)));
  // Collinear: overlapping counts, disjoint does not.
  EXPECT_TRUE(Geometry::checkIntersectionOfLines(Vector2f(0.f, 0.f), Vector2f(2.f, 0.f), Vector2f(1.f, 0.f), Vector2f(3.f, 0.f)));
  EXPECT_FALSE(Geometry::checkIntersectionOfLines(Vector2f(0.f, 0.f), Vector2f(1.f, 0.f), Vector2f(2.f, 0.f), Vector2f(3.f, 0.f)));
}

TEST(GeometryTest, IntersectionOfInfiniteLines)
{
  Vector2f p;
  ASSERT_TRUE(Geometry::getIntersectionOfLines(Geometry::Line(Vector2f(0.f, 0.f), Vector2f(1.f, 1.f)), Geometry::Line(Vector2f(0.f, 2.f), Vector2f(1.f, -1.f)), p));
  expectVectorNear(p, Vector2f(1.f, 1.f));
  ASSERT_TRUE(Geometry::getIntersectionOfLines(Geometry::Line(Vector2f(0.f, 0.f), Vector2f(1.f, 0.f)), Geometry::Line(Vector2f(5.f, 5.f), Vector2f(0.f, 1.f)), p));
  expectVectorNear(p, Vector2f(5.f, 0.f));

  p = Vector2f(7.f, 7.f);
  EXPECT_FALSE(Geometry::getIntersectionOfLines(Geometry::Line(Vector2f(0.f, 0.f), Vector2f(1.f, 1.f)), Geometry::Line(Vector2f(0.f, 1.f), Vector2f(2.f, 2.f)), p));
  EXPECT_EQ(p, Vector2f(7.f, 7.f));
}

TEST(GeometryTest, IntersectionOfRaysFactor)
{
  float factor = -1.f;
  ASSERT_TRUE(Geometry::getIntersectionOfRaysFactor(Geometry::Line(Vector2f(0.f, 0.f), Vector2f(4.f, 0.f)), Geometry::Line(Vector2f(1.f, -1.f), Vector2f(0.f, 2.f)), factor));
  EXPECT_FLOAT_EQ(factor, 0.25f);
  // Both lines are segments base .. base + direction.
  EXPECT_FALSE(Geometry::getIntersectionOfRaysFactor(Geometry::Line(Vector2f(0.f, 0.f), Vector2f(4.f, 0.f)), Geometry::Line(Vector2f(1.f, -1.f), Vector2f(0.f, 0.5f)), factor));
  EXPECT_FALSE(Geometry::getIntersectionOfRaysFactor(Geometry::Line(Vector2f(0.f, 0.f), Vector2f(4.f, 0.f)), Geometry::Line(Vector2f(5.f, -1.f), Vector2f(0.f, 2.f)), factor));
  EXPECT_FALSE(Geometry::getIntersectionOfRaysFactor(Geometry::Line(Vector2f(0.f, 0.f), Vector2f(4.f, 0.f)), Geometry::Line(Vector2f(0.f, 1.f), Vector2f(4.f, 0.f)), factor));
  ASSERT_TRUE(Geometry::getIntersectionOfRaysFactor(Geometry::Line(Vector2f(0.f, 0.f), Vector2f(4.f, 0.f)), Geometry::Line(Vector2f(4.f, 0.f), Vector2f(0.f, 2.f)), factor));
  EXPECT_FLOAT_EQ(factor, 1.f);
}

TEST(GeometryTest, IntersectionOfLineAndConvexPolygon)
{
  const std::vector<Vector2f> counterclockwise = {Vector2f(-1.f, -1.f), Vector2f(1.f, -1.f), Vector2f(1.f, 1.f), Vector2f(-1.f, 1.f)};
  const std::vector<Vector2f> clockwise(counterclockwise.rbegin(), counterclockwise.rend());
  const Geometry::Line line(Vector2f(0.f, 0.f), Vector2f(1.f, 0.f));
  Vector2f p;
  ASSERT_TRUE(Geometry::getIntersectionOfLineAndConvexPolygon(counterclockwise, line, p));
  expectVectorNear(p, Vector2f(-1.f, 0.f));
  ASSERT_TRUE(Geometry::getIntersectionOfLineAndConvexPolygon(clockwise, line, p));
  expectVectorNear(p, Vector2f(1.f, 0.f));
  EXPECT_FALSE(Geometry::getIntersectionOfLineAndConvexPolygon(counterclockwise, Geometry::Line(Vector2f(0.f, 3.f), Vector2f(1.f, 0.f)), p));
  EXPECT_FALSE(Geometry::getIntersectionOfLineAndConvexPolygon({}, line, p));
}

TEST(GeometryTest, DistanceToLineIsSigned)
{
  const Geometry::Line line(Vector2f(0.f, 0.f), Vector2f(2.f, 0.f));
  EXPECT_FLOAT_EQ(Geometry::getDistanceToLine(line, Vector2f(1.f, 3.f)), -3.f);
  EXPECT_FLOAT_EQ(Geometry::getDistanceToLine(line, Vector2f(1.f, -3.f)), 3.f);
  EXPECT_FLOAT_EQ(Geometry::getDistanceToLine(line, Vector2f(100.f, -3.f)), 3.f);
  EXPECT_FLOAT_EQ(Geometry::getDistanceToLine(line, Vector2f(5.f, 0.f)), 0.f);
  EXPECT_FLOAT_EQ(Geometry::getDistanceToLine(Geometry::Line(Vector2f(0.f, 0.f), Vector2f(-1.f, 0.f)), Vector2f(0.f, 3.f)), 3.f);
  EXPECT_FLOAT_EQ(Geometry::getDistanceToLine(Geometry::Line(Vector2f(1.f, 1.f), Vector2f(1.f, 1.f)), Vector2f(0.f, 2.f)), -std::sqrt(2.f));
  EXPECT_FLOAT_EQ(Geometry::getDistanceToLine(Geometry::Line(Vector2f(1.f, 1.f), Vector2f(0.f, 0.f)), Vector2f(4.f, 5.f)), 5.f);
}

TEST(GeometryTest, DistanceToEdge)
{
  const Geometry::Line edge(Vector2f(0.f, 0.f), Vector2f(10.f, 0.f));
  EXPECT_FLOAT_EQ(Geometry::getDistanceToEdge(edge, Vector2f(5.f, 3.f)), 3.f);
  EXPECT_FLOAT_EQ(Geometry::getDistanceToEdge(edge, Vector2f(5.f, -3.f)), 3.f);
  EXPECT_FLOAT_EQ(Geometry::getDistanceToEdge(edge, Vector2f(-3.f, 4.f)), 5.f);
  EXPECT_FLOAT_EQ(Geometry::getDistanceToEdge(edge, Vector2f(13.f, 4.f)), 5.f);
  EXPECT_FLOAT_EQ(Geometry::getDistanceToEdge(Geometry::Line(Vector2f(1.f, 1.f), Vector2f(0.f, 0.f)), Vector2f(4.f, 5.f)), 5.f);
}

TEST(GeometryTest, Distance)
{
  EXPECT_FLOAT_EQ(Geometry::distance(Vector2f(1.f, 1.f), Vector2f(4.f, 5.f)), 5.f);
  EXPECT_FLOAT_EQ(Geometry::distance(Vector2i(1, 1), Vector2i(-2, -3)), 5.f);
}

TEST(GeometryTest, PointInsideRectangle)
{
  EXPECT_TRUE(Geometry::isPointInsideRectangle(Vector2f(0.f, 0.f), Vector2f(2.f, 1.f), Vector2f(1.f, 0.5f)));
  EXPECT_TRUE(Geometry::isPointInsideRectangle(Vector2f(0.f, 0.f), Vector2f(2.f, 1.f), Vector2f(2.f, 1.f)));
  EXPECT_FALSE(Geometry::isPointInsideRectangle(Vector2f(0.f, 0.f), Vector2f(2.f, 1.f), Vector2f(2.1f, 0.5f)));
  // With the corners swapped only the order-independent variants still work.
  EXPECT_FALSE(Geometry::isPointInsideRectangle(Vector2f(2.f, 1.f), Vector2f(0.f, 0.f), Vector2f(1.f, 0.5f)));
  EXPECT_TRUE(Geometry::isPointInsideRectangle2(Vector2f(2.f, 1.f), Vector2f(0.f, 0.f), Vector2f(1.f, 0.5f)));
  EXPECT_TRUE(Geometry::isPointInsideRectangle2(Vector2f(2.f, 0.f), Vector2f(0.f, 1.f), Vector2f(1.f, 0.5f)));
  EXPECT_FALSE(Geometry::isPointInsideRectangle2(Vector2f(2.f, 0.f), Vector2f(0.f, 1.f), Vector2f(1.f, 1.5f)));
  EXPECT_TRUE(Geometry::isPointInsideRectangle(Geometry::Rect(Vector2f(2.f, 1.f), Vector2f(0.f, 0.f)), Vector2f(0.f, 0.f)));
  EXPECT_FALSE(Geometry::isPointInsideRectangle(Geometry::Rect(Vector2f(2.f, 1.f), Vector2f(0.f, 0.f)), Vector2f(-0.1f, 0.f)));
  EXPECT_TRUE(Geometry::isPointInsideRectangle(Vector2i(0, 0), Vector2i(2, 2), Vector2i(2, 0)));
  EXPECT_FALSE(Geometry::isPointInsideRectangle(Vector2i(0, 0), Vector2i(2, 2), Vector2i(3, 0)));
}

TEST(GeometryTest, PointInsideConvexPolygon)
{
  const Vector2f counterclockwise[] = {Vector2f(0.f, 0.f), Vector2f(4.f, 0.f), Vector2f(4.f, 4.f), Vector2f(0.f, 4.f)};
  const Vector2f clockwise[] = {Vector2f(0.f, 0.f), Vector2f(0.f, 4.f), Vector2f(4.f, 4.f), Vector2f(4.f, 0.f)};
  for(const Vector2f* polygon : {counterclockwise, clockwise})
  {
    EXPECT_TRUE(Geometry::isPointInsideConvexPolygon(polygon, 4, Vector2f(2.f, 2.f)));
    EXPECT_TRUE(Geometry::isPointInsideConvexPolygon(polygon, 4, Vector2f(4.f, 2.f)));
    EXPECT_TRUE(Geometry::isPointInsideConvexPolygon(polygon, 4, Vector2f(0.f, 0.f)));
    EXPECT_FALSE(Geometry::isPointInsideConvexPolygon(polygon, 4, Vector2f(5.f, 2.f)));
    EXPECT_FALSE(Geometry::isPointInsideConvexPolygon(polygon, 4, Vector2f(-1.f, -1.f)));
  }
  const Vector2f triangle[] = {Vector2f(0.f, 0.f), Vector2f(4.f, 0.f), Vector2f(0.f, 4.f)};
  EXPECT_TRUE(Geometry::isPointInsideConvexPolygon(triangle, 3, Vector2f(1.f, 1.f)));
  EXPECT_FALSE(Geometry::isPointInsideConvexPolygon(triangle, 3, Vector2f(3.f, 3.f)));
}

TEST(GeometryTest, PointInsidePolygon)
{
  // An L shape: the notch at the top right is outside.
  const std::vector<Vector3f> l = {Vector3f(0.f, 0.f, 0.f), Vector3f(4.f, 0.f, 0.f), Vector3f(4.f, 2.f, 0.f), Vector3f(2.f, 2.f, 0.f),
    Vector3f(2.f, 4.f, 0.f), Vector3f(0.f, 4.f, 0.f)};
  EXPECT_TRUE(Geometry::isPointInsidePolygon(Vector3f(1.f, 3.f, 0.f), l));
  EXPECT_TRUE(Geometry::isPointInsidePolygon(Vector3f(3.f, 1.f, 7.f), l));
  EXPECT_FALSE(Geometry::isPointInsidePolygon(Vector3f(3.f, 3.f, 0.f), l));
  EXPECT_FALSE(Geometry::isPointInsidePolygon(Vector3f(5.f, 1.f, 0.f), l));
  EXPECT_FALSE(Geometry::isPointInsidePolygon(Vector3f(1.f, 1.f, 0.f), {}));
}

TEST(GeometryTest, ClipPointInsideRectangle)
{
  Vector2i p(5, -3);
  EXPECT_TRUE(Geometry::clipPointInsideRectangle(Vector2i(0, 0), Vector2i(4, 4), p));
  EXPECT_EQ(p, Vector2i(4, 0));
  EXPECT_FALSE(Geometry::clipPointInsideRectangle(Vector2i(0, 0), Vector2i(4, 4), p));
  Vector2f f(1.5f, 9.f);
  EXPECT_TRUE(Geometry::clipPointInsideRectangle(Vector2i(0, 0), Vector2i(4, 4), f));
  EXPECT_EQ(f, Vector2f(1.5f, 4.f));
}

TEST(GeometryTest, IntersectionPointsOfLineAndRectangle)
{
  const Vector2f bottomLeft(-2.f, -1.f);
  const Vector2f topRight(2.f, 1.f);
  Vector2f p1, p2;
  ASSERT_TRUE(Geometry::getIntersectionPointsOfLineAndRectangle(bottomLeft, topRight, Geometry::Line(Vector2f(0.f, 0.f), Vector2f(1.f, 0.f)), p1, p2));
  expectVectorNear(p1, Vector2f(-2.f, 0.f));
  expectVectorNear(p2, Vector2f(2.f, 0.f));
  // The order follows the direction of the line.
  ASSERT_TRUE(Geometry::getIntersectionPointsOfLineAndRectangle(bottomLeft, topRight, Geometry::Line(Vector2f(5.f, 0.5f), Vector2f(-1.f, 0.f)), p1, p2));
  expectVectorNear(p1, Vector2f(2.f, 0.5f));
  expectVectorNear(p2, Vector2f(-2.f, 0.5f));
  ASSERT_TRUE(Geometry::getIntersectionPointsOfLineAndRectangle(bottomLeft, topRight, Geometry::Line(Vector2f(0.f, 5.f), Vector2f(0.f, -3.f)), p1, p2));
  expectVectorNear(p1, Vector2f(0.f, 1.f));
  expectVectorNear(p2, Vector2f(0.f, -1.f));
  // A diagonal through two corners.
  ASSERT_TRUE(Geometry::getIntersectionPointsOfLineAndRectangle(bottomLeft, topRight, Geometry::Line(Vector2f(0.f, 0.f), Vector2f(2.f, 1.f)), p1, p2));
  expectVectorNear(p1, bottomLeft);
  expectVectorNear(p2, topRight);
  // Touching a single corner.
  ASSERT_TRUE(Geometry::getIntersectionPointsOfLineAndRectangle(bottomLeft, topRight, Geometry::Line(Vector2f(3.f, 0.f), Vector2f(-1.f, 1.f)), p1, p2));
  expectVectorNear(p1, Vector2f(2.f, 1.f));
  EXPECT_EQ(p1, p2);
  EXPECT_FALSE(Geometry::getIntersectionPointsOfLineAndRectangle(bottomLeft, topRight, Geometry::Line(Vector2f(0.f, 3.f), Vector2f(1.f, 0.f)), p1, p2));

  Vector2i i1, i2;
  ASSERT_TRUE(Geometry::getIntersectionPointsOfLineAndRectangle(Vector2i(0, 0), Vector2i(639, 479), Geometry::Line(Vector2f(0.f, 240.5f), Vector2f(1.f, 0.f)), i1, i2));
  EXPECT_EQ(i1, Vector2i(0, 240));
  EXPECT_EQ(i2, Vector2i(639, 240));
}

TEST(GeometryTest, GetCircleThroughThreePoints)
{
  const Geometry::Circle c = Geometry::getCircle(Vector2i(0, 0), Vector2i(2, 0), Vector2i(0, 2));
  expectVectorNear(c.center, Vector2f(1.f, 1.f));
  EXPECT_NEAR(c.radius, std::sqrt(2.f), 1e-5f);
  const Geometry::Circle collinear = Geometry::getCircle(Vector2i(0, 0), Vector2i(1, 1), Vector2i(2, 2));
  EXPECT_EQ(collinear.radius, 0.f);
  EXPECT_EQ(collinear.center, Vector2f::Zero());
}

TEST(GeometryTest, PointLeftOfLine)
{
  EXPECT_TRUE(Geometry::isPointLeftOfLine(Vector2f(0.f, 0.f), Vector2f(1.f, 0.f), Vector2f(5.f, 1.f)));
  EXPECT_FALSE(Geometry::isPointLeftOfLine(Vector2f(0.f, 0.f), Vector2f(1.f, 0.f), Vector2f(5.f, -1.f)));
  EXPECT_FALSE(Geometry::isPointLeftOfLine(Vector2f(0.f, 0.f), Vector2f(1.f, 0.f), Vector2f(5.f, 0.f)));
  EXPECT_TRUE(Geometry::isPointLeftOfLine(Vector2f(0.f, 0.f), Vector2f(-1.f, 0.f), Vector2f(0.f, -1.f)));
}

TEST(GeometryTest, OrthogonalProjection)
{
  expectVectorNear(Geometry::getOrthogonalProjectionOfPointOnLine(Vector2f(0.f, 0.f), Vector2f(1.f, 0.f), Vector2f(3.f, 4.f)), Vector2f(3.f, 0.f));
  const Vector2f diagonal = Vector2f(1.f, 1.f).normalized();
  expectVectorNear(Geometry::getOrthogonalProjectionOfPointOnLine(Vector2f(1.f, 0.f), diagonal, Vector2f(1.f, 2.f)), Vector2f(2.f, 1.f));
}

TEST(GeometryTest, ShapesStreamTheirFields)
{
  Geometry::Circle c(Vector2f(1.f, 2.f), 3.f);
  MathTest::RecordingOut circleOut;
  circleOut << c;
  EXPECT_EQ(circleOut.text.str(), "{center={x=1;y=2;};radius=3;}");

  Geometry::Line l(Vector2f(1.f, 2.f), Vector2f(3.f, 4.f));
  MathTest::RecordingOut lineOut;
  lineOut << l;
  EXPECT_EQ(lineOut.text.str(), "{base={x=1;y=2;};direction={x=3;y=4;};}");

  Geometry::Rect r(Vector2f(1.f, 2.f), Vector2f(3.f, 4.f));
  MathTest::RecordingOut rectOut;
  rectOut << r;
  EXPECT_EQ(rectOut.text.str(), "{a={x=1;y=2;};b={x=3;y=4;};}");

  MathTest::MapIn in;
  in.values = {{"center.x", -1.0}, {"center.y", 5.0}, {"radius", 0.5}};
  Geometry::Circle read;
  in >> read;
  EXPECT_EQ(read.center, Vector2f(-1.f, 5.f));
  EXPECT_EQ(read.radius, 0.5f);
}

TEST(GeometryTest, MathTypesAreStreamableAttributes)
{
  MathAttributes attributes;
  attributes.pose = Pose2f(0.5f, 1.f, 2.f);
  attributes.line = Geometry::Line(Vector2f(0.f, 1.f), Vector2f(2.f, 0.f));
  MathTest::RecordingOut out;
  out << attributes;
  EXPECT_EQ(out.text.str(), "{pose={rotation=a0.5;translation={x=1;y=2;};};angles={min=a-1;max=a1;};"
                            "circle={center={x=3;y=4;};radius=5;};line={base={x=0;y=1;};direction={x=2;y=0;};};}");
}
