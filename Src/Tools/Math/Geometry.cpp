/**
 * @file Tools/Math/Geometry.cpp
 *
 * Implements the functions of the namespace Geometry and the streaming of its shapes.
 */

#include "Tools/Math/Geometry.h"
#include "Tools/Math/BHMath.h"
#include "Tools/Streams/InOut.h"
#include <algorithm>
#include <cmath>
#include <utility>

namespace
{
  /** The z component of the cross product of two plane vectors. */
  float cross(const Vector2f& a, const Vector2f& b)
  {
    return a.x() * b.y() - a.y() * b.x();
  }

  /**
   * The orientation of the path p0 -> p1 -> p2: 1 for a left turn, -1 for a right turn. If the
   * points are collinear: -1 if p2 lies behind p0, 0 if it lies on the segment p0 p1, 1 if beyond p1.
   */
  int orientation(const Vector2f& p0, const Vector2f& p1, const Vector2f& p2)
  {
    const Vector2f d1 = p1 - p0;
    const Vector2f d2 = p2 - p0;
    const float lhs = d1.x() * d2.y();
    const float rhs = d1.y() * d2.x();
    if(lhs > rhs)
      return 1;
    if(lhs < rhs)
      return -1;
    if(d1.x() * d2.x() < 0.f || d1.y() * d2.y() < 0.f)
      return -1;
    return d1.squaredNorm() >= d2.squaredNorm() ? 0 : 1;
  }

  /**
   * Up to two distinct points (at least 0.1 apart) where an infinite line meets the border of a
   * rectangle, sorted along the line's direction.
   * @return The number of points found.
   */
  int crossingsOfRectangle(const Vector2f& bottomLeft, const Vector2f& topRight, const Geometry::Line& line, Vector2f points[2])
  {
    int count = 0;
    for(int axis = 0; axis < 2; ++axis)
    {
      if(line.direction(axis) == 0.f)
        continue; // The line is parallel to the borders on which this coordinate is constant.
      const int other = 1 - axis;
      for(const float border : {bottomLeft(axis), topRight(axis)})
      {
        const float t = (border - line.base(axis)) / line.direction(axis);
        const float coordinate = line.base(other) + t * line.direction(other);
        if(coordinate < bottomLeft(other) || coordinate > topRight(other) || count == 2)
          continue;
        Vector2f point;
        point(axis) = border;
        point(other) = coordinate;
        // A line through a corner meets two borders there.
        if(count == 0 || (point - points[0]).norm() > 0.1f)
          points[count++] = point;
      }
    }
    if(count == 2 && (points[1] - points[0]).dot(line.direction) < 0.f)
      std::swap(points[0], points[1]);
    return count;
  }
}

void Geometry::Circle::serialize(In* in, Out* out)
{
  Streaming::streamIt(in, out, "center", center);
  Streaming::streamIt(in, out, "radius", radius);
}

void Geometry::Rect::serialize(In* in, Out* out)
{
  Streaming::streamIt(in, out, "a", a);
  Streaming::streamIt(in, out, "b", b);
}

void Geometry::Line::serialize(In* in, Out* out)
{
  Streaming::streamIt(in, out, "base", base);
  Streaming::streamIt(in, out, "direction", direction);
}

void Geometry::Line::normalizeDirection()
{
  direction.normalize();
}

float Geometry::angleTo(const Pose2f& from, const Vector2f& to)
{
  return (to - from.translation).rotated(-from.rotation).angle();
}

Geometry::Circle Geometry::getCircle(const Vector2i& point1, const Vector2i& point2, const Vector2i& point3)
{
  const Vector2f a = point1.cast<float>();
  const Vector2f b = point2.cast<float>();
  const Vector2f c = point3.cast<float>();
  const float d = 2.f * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
  if(d == 0.f)
    return Circle();
  const float a2 = a.squaredNorm();
  const float b2 = b.squaredNorm();
  const float c2 = c.squaredNorm();
  const Vector2f center((a2 * (b.y() - c.y()) + b2 * (c.y() - a.y()) + c2 * (a.y() - b.y())) / d,
    (a2 * (c.x() - b.x()) + b2 * (a.x() - c.x()) + c2 * (b.x() - a.x())) / d);
  return Circle(center, (a - center).norm());
}

int Geometry::getIntersectionOfCircles(const Circle& c1, const Circle& c2, Vector2f& p1, Vector2f& p2)
{
  const Vector2f offset = c2.center - c1.center;
  const float d = offset.norm();
  if(d == 0.f || d > c1.radius + c2.radius || d < std::abs(c1.radius - c2.radius))
    return 0;

  // Distance from c1.center to the chord through both intersections, and half the chord's length.
  const float a = (sqr(c1.radius) - sqr(c2.radius) + sqr(d)) / (2.f * d);
  const float h = std::sqrt(std::max(0.f, sqr(c1.radius) - sqr(a)));
  const Vector2f chordCenter = c1.center + offset * (a / d);
  const Vector2f halfChord = Vector2f(-offset.y(), offset.x()) * (h / d);
  p1 = chordCenter + halfChord;
  p2 = chordCenter - halfChord;
  return p1 == p2 ? 1 : 2;
}

int Geometry::getIntersectionOfLineAndCircle(const Line& line, const Circle& circle, Vector2f& firstIntersection, Vector2f& secondIntersection)
{
  // Solve |base + t * direction - center|^2 = radius^2 for t.
  const float a = line.direction.squaredNorm();
  if(a == 0.f)
    return 0;
  const Vector2f fromCenter = line.base - circle.center;
  const float halfP = line.direction.dot(fromCenter) / a;
  const float q = (fromCenter.squaredNorm() - sqr(circle.radius)) / a;
  const float radicand = sqr(halfP) - q;
  if(radicand < 0.f)
    return 0;
  const float root = std::sqrt(radicand);
  firstIntersection = line.base + line.direction * (-halfP + root);
  secondIntersection = line.base + line.direction * (-halfP - root);
  return radicand == 0.f ? 1 : 2;
}

bool Geometry::checkIntersectionOfLines(const Vector2f& l1p1, const Vector2f& l1p2, const Vector2f& l2p1, const Vector2f& l2p2)
{
  return orientation(l1p1, l1p2, l2p1) * orientation(l1p1, l1p2, l2p2) <= 0 && orientation(l2p1, l2p2, l1p1) * orientation(l2p1, l2p2, l1p2) <= 0;
}

bool Geometry::getIntersectionOfLines(const Line& line1, const Line& line2, Vector2f& intersection)
{
  const float denominator = cross(line1.direction, line2.direction);
  if(denominator == 0.f)
    return false;
  const float t = cross(line2.base - line1.base, line2.direction) / denominator;
  intersection = line1.base + line1.direction * t;
  return true;
}

bool Geometry::getIntersectionOfRaysFactor(const Line& ray1, const Line& ray2, float& factor)
{
  // ray1.base + k * ray1.direction == ray2.base + l * ray2.direction
  const float denominator = cross(ray1.direction, ray2.direction);
  if(denominator == 0.f)
    return false;
  const Vector2f offset = ray2.base - ray1.base;
  const float k = cross(offset, ray2.direction) / denominator;
  const float l = cross(offset, ray1.direction) / denominator;
  if(k < 0.f || k > 1.f || l < 0.f || l > 1.f)
    return false;
  factor = k;
  return true;
}

bool Geometry::getIntersectionOfLineAndConvexPolygon(const std::vector<Vector2f>& polygon, const Line& direction, Vector2f& intersection)
{
  const Vector2f lineEnd = direction.base + direction.direction;
  for(std::size_t i = 0; i < polygon.size(); ++i)
  {
    const Vector2f& from = polygon[i];
    const Vector2f& to = polygon[(i + 1) % polygon.size()];
    if(isPointLeftOfLine(direction.base, lineEnd, from) && !isPointLeftOfLine(direction.base, lineEnd, to) && getIntersectionOfLines(direction, Line(from, to - from), intersection))
      return true;
  }
  return false;
}

float Geometry::getDistanceToLine(const Line& line, const Vector2f& point)
{
  const float length = line.direction.norm();
  if(length == 0.f)
    return distance(point, line.base);
  // Positive on the right: the normal is the direction rotated clockwise.
  return cross(point - line.base, line.direction) / length;
}

float Geometry::getDistanceToEdge(const Line& line, const Vector2f& point)
{
  const float squaredLength = line.direction.squaredNorm();
  if(squaredLength == 0.f)
    return distance(point, line.base);
  const float t = (point - line.base).dot(line.direction) / squaredLength;
  if(t < 0.f)
    return distance(point, line.base);
  if(t > 1.f)
    return distance(point, line.base + line.direction);
  return std::abs(getDistanceToLine(line, point));
}

float Geometry::distance(const Vector2f& point1, const Vector2f& point2)
{
  return (point2 - point1).norm();
}

float Geometry::distance(const Vector2i& point1, const Vector2i& point2)
{
  return (point2 - point1).cast<float>().norm();
}

bool Geometry::isPointInsideRectangle(const Vector2f& bottomLeftCorner, const Vector2f& topRightCorner, const Vector2f& point)
{
  return point.x() >= bottomLeftCorner.x() && point.x() <= topRightCorner.x() && point.y() >= bottomLeftCorner.y() && point.y() <= topRightCorner.y();
}

bool Geometry::isPointInsideRectangle(const Vector2i& bottomLeftCorner, const Vector2i& topRightCorner, const Vector2i& point)
{
  return point.x() >= bottomLeftCorner.x() && point.x() <= topRightCorner.x() && point.y() >= bottomLeftCorner.y() && point.y() <= topRightCorner.y();
}

bool Geometry::isPointInsideRectangle2(const Vector2f& corner1, const Vector2f& corner2, const Vector2f& point)
{
  return isPointInsideRectangle(Vector2f(corner1.cwiseMin(corner2)), Vector2f(corner1.cwiseMax(corner2)), point);
}

bool Geometry::isPointInsideRectangle(const Rect& rect, const Vector2f& point)
{
  return isPointInsideRectangle2(rect.a, rect.b, point);
}

bool Geometry::isPointInsideConvexPolygon(const Vector2f polygon[], const int numberOfPoints, const Vector2f& point)
{
  // Inside means the same turn direction towards the point for every edge; on an edge counts as inside.
  const int first = orientation(polygon[0], polygon[1], point);
  if(first == 0)
    return true;
  for(int i = 1; i < numberOfPoints; ++i)
  {
    const int current = orientation(polygon[i], polygon[(i + 1) % numberOfPoints], point);
    if(current == 0)
      return true;
    if(current != first)
      return false;
  }
  return true;
}

bool Geometry::isPointInsidePolygon(const Vector3f& point, const std::vector<Vector3f>& polygon)
{
  // Count the edges crossed by the ray from the point towards -x.
  bool inside = false;
  for(std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
  {
    const Vector3f& a = polygon[i];
    const Vector3f& b = polygon[j];
    if((a.y() < point.y()) != (b.y() < point.y()))
    {
      const float x = a.x() + (point.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      if(x < point.x())
        inside = !inside;
    }
  }
  return inside;
}

bool Geometry::clipPointInsideRectangle(const Vector2i& bottomLeftCorner, const Vector2i& topRightCorner, Vector2i& point)
{
  bool clipped = false;
  for(int i = 0; i < 2; ++i)
    if(point(i) < bottomLeftCorner(i))
    {
      point(i) = bottomLeftCorner(i);
      clipped = true;
    }
    else if(point(i) > topRightCorner(i))
    {
      point(i) = topRightCorner(i);
      clipped = true;
    }
  return clipped;
}

bool Geometry::clipPointInsideRectangle(const Vector2i& bottomLeftCorner, const Vector2i& topRightCorner, Vector2f& point)
{
  bool clipped = false;
  for(int i = 0; i < 2; ++i)
    if(point(i) < static_cast<float>(bottomLeftCorner(i)))
    {
      point(i) = static_cast<float>(bottomLeftCorner(i));
      clipped = true;
    }
    else if(point(i) > static_cast<float>(topRightCorner(i)))
    {
      point(i) = static_cast<float>(topRightCorner(i));
      clipped = true;
    }
  return clipped;
}

bool Geometry::getIntersectionPointsOfLineAndRectangle(const Vector2f& bottomLeft, const Vector2f& topRight,
  const Line& line, Vector2f& point1, Vector2f& point2)
{
  Vector2f points[2];
  const int count = crossingsOfRectangle(bottomLeft, topRight, line, points);
  if(count == 0)
    return false;
  point1 = points[0];
  point2 = points[count - 1];
  return true;
}

bool Geometry::getIntersectionPointsOfLineAndRectangle(const Vector2i& bottomLeft, const Vector2i& topRight,
  const Line& line, Vector2i& point1, Vector2i& point2)
{
  Vector2f points[2];
  const int count = crossingsOfRectangle(bottomLeft.cast<float>(), topRight.cast<float>(), line, points);
  if(count == 0)
    return false;
  point1 = points[0].cast<int>();
  point2 = points[count - 1].cast<int>();
  return true;
}

bool Geometry::isPointLeftOfLine(const Vector2f& start, const Vector2f& end, const Vector2f& point)
{
  return cross(end - start, point - start) > 0.f;
}

Vector2f Geometry::getOrthogonalProjectionOfPointOnLine(const Vector2f& base, const Vector2f& dir, const Vector2f& point)
{
  return base + dir * (point - base).dot(dir);
}
