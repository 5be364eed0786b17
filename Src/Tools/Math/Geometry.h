/**
 * @file Tools/Math/Geometry.h
 *
 * Declares the namespace Geometry: circles, rectangles and lines in the plane, and functions for
 * intersections, distances and containment tests.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Math/Pose2f.h"
#include "Tools/Streams/Streamable.h"
#include <vector>

namespace Geometry
{
  /** A circle, streamed as {center; radius;}. */
  struct Circle : public Streamable
  {
    Circle() = default;
    Circle(const Vector2f& c, float r) : center(c), radius(r) {}

    void serialize(In* in, Out* out) override;

    Vector2f center = Vector2f::Zero(); /**< The center. */
    float radius = 0.f; /**< The radius. */
  };

  /** An axis-aligned rectangle given by two opposite corners in any order, streamed as {a; b;}. */
  struct Rect : public Streamable
  {
    Rect() = default;
    Rect(const Vector2f& a, const Vector2f& b) : a(a), b(b) {}

    void serialize(In* in, Out* out) override;

    Vector2f a = Vector2f::Zero(); /**< One corner. */
    Vector2f b = Vector2f::Zero(); /**< The opposite corner. */
  };

  /**
   * A line through base along direction. Depending on the function it stands for the infinite line,
   * the ray from base or the segment from base to base + direction. Streamed as {base; direction;}.
   */
  struct Line : public Streamable
  {
    Line() = default;
    Line(const Vector2f& base, const Vector2f& direction) : base(base), direction(direction) {}
    Line(const Vector2i& base, const Vector2f& direction) : base(base.cast<float>()), direction(direction) {}
    Line(const Vector2i& base, const Vector2i& direction) : base(base.cast<float>()), direction(direction.cast<float>()) {}

    /**
     * The line starting at the position of a pose in the direction of its rotation.
     * @param base The pose.
     * @param length The length of the direction vector.
     */
    Line(const Pose2f& base, float length = 1.f) : base(base.translation), direction(Vector2f::polar(length, base.rotation)) {}

    Line(float baseX, float baseY, float directionX, float directionY) : base(baseX, baseY), direction(directionX, directionY) {}

    /** Scales the direction to length 1. */
    void normalizeDirection();

    void serialize(In* in, Out* out) override;

    Vector2f base = Vector2f::Zero(); /**< A point on the line. */
    Vector2f direction = Vector2f::Zero(); /**< The direction (not necessarily normalised). */
  };

  /**
   * The direction of a point as seen from a pose.
   * @param from The pose.
   * @param to The point in the pose's parent coordinate system.
   * @return The angle relative to the pose's rotation, in [-pi, pi].
   */
  float angleTo(const Pose2f& from, const Vector2f& to);

  /**
   * The circle through three points.
   * @return The circle; center (0, 0) and radius 0 if the points are collinear.
   */
  Circle getCircle(const Vector2i& point1, const Vector2i& point2, const Vector2i& point3);

  /**
   * The intersections of two circles.
   * @param p1 The first intersection (set if the result is > 0).
   * @param p2 The second intersection (equal to p1 if the result is 1).
   * @return The number of intersections: 0 if the circles are apart, one contains the other or
   *         they are concentric; 1 if they touch; 2 otherwise.
   */
  int getIntersectionOfCircles(const Circle& c1, const Circle& c2, Vector2f& p1, Vector2f& p2);

  /**
   * The intersections of an infinite line and a circle.
   * @param firstIntersection The intersection further along the line's direction (set if the result is > 0).
   * @param secondIntersection The other one (equal to the first if the result is 1).
   * @return The number of intersections (0, 1 if the line is a tangent, or 2).
   */
  int getIntersectionOfLineAndCircle(const Line& line, const Circle& circle, Vector2f& firstIntersection, Vector2f& secondIntersection);

  /**
   * Whether two segments intersect; touching (also at an end point) and overlapping collinear
   * segments count as intersecting.
   */
  bool checkIntersectionOfLines(const Vector2f& l1p1, const Vector2f& l1p2, const Vector2f& l2p1, const Vector2f& l2p2);

  /**
   * The intersection of two infinite lines.
   * @param intersection The intersection (only set if the result is true).
   * @return false if the lines are parallel.
   */
  [[nodiscard]] bool getIntersectionOfLines(const Line& line1, const Line& line2, Vector2f& intersection);

  /**
   * Whether the segments base to base + direction of two lines intersect.
   * @param factor Set to k with ray1.base + k * ray1.direction being the intersection, k in [0, 1].
   * @return false if the segments are parallel or do not intersect.
   */
  [[nodiscard]] bool getIntersectionOfRaysFactor(const Line& ray1, const Line& ray2, float& factor);

  /**
   * Where an infinite line crosses an edge of a convex polygon that leads from the line's left side
   * to its right side (for a counterclockwise polygon the point where the line enters it, for a
   * clockwise one where it leaves it).
   * @param polygon The corners.
   * @param direction The line.
   * @param intersection The crossing (only set if the result is true).
   */
  [[nodiscard]] bool getIntersectionOfLineAndConvexPolygon(const std::vector<Vector2f>& polygon, const Line& direction, Vector2f& intersection);

  /**
   * The signed distance of a point to an infinite line: positive to the right of the direction,
   * negative to the left. For a direction of length 0 the (unsigned) distance to base.
   */
  float getDistanceToLine(const Line& line, const Vector2f& point);

  /** The (unsigned) distance of a point to the segment from line.base to line.base + line.direction. */
  float getDistanceToEdge(const Line& line, const Vector2f& point);

  float distance(const Vector2f& point1, const Vector2f& point2);
  float distance(const Vector2i& point1, const Vector2i& point2);

  /** Whether a point lies inside or on the border of a rectangle given by its smallest and largest corner. */
  [[nodiscard]] bool isPointInsideRectangle(const Vector2f& bottomLeftCorner, const Vector2f& topRightCorner, const Vector2f& point);
  [[nodiscard]] bool isPointInsideRectangle(const Vector2i& bottomLeftCorner, const Vector2i& topRightCorner, const Vector2i& point);

  /** Whether a point lies inside or on the border of a rectangle given by two opposite corners in any order. */
  [[nodiscard]] bool isPointInsideRectangle2(const Vector2f& corner1, const Vector2f& corner2, const Vector2f& point);
  [[nodiscard]] bool isPointInsideRectangle(const Rect& rect, const Vector2f& point);

  /**
   * Whether a point lies inside or on the border of a convex polygon (corners in either orientation).
   * @param polygon The corners.
   * @param numberOfPoints The number of corners (at least 2).
   */
  [[nodiscard]] bool isPointInsideConvexPolygon(const Vector2f polygon[], const int numberOfPoints, const Vector2f& point);

  /** Whether the x-y projection of a point lies inside a (possibly concave) polygon (even-odd rule). */
  [[nodiscard]] bool isPointInsidePolygon(const Vector3f& point, const std::vector<Vector3f>& polygon);

  /**
   * Moves a point into a rectangle.
   * @return Whether the point had to be moved.
   */
  [[nodiscard]] bool clipPointInsideRectangle(const Vector2i& bottomLeftCorner, const Vector2i& topRightCorner, Vector2i& point);
  [[nodiscard]] bool clipPointInsideRectangle(const Vector2i& bottomLeftCorner, const Vector2i& topRightCorner, Vector2f& point);

  /**
   * Where an infinite line crosses the border of an axis-aligned rectangle.
   * @param bottomLeft The corner with the smallest coordinates.
   * @param topRight The corner with the largest coordinates.
   * @param line The line.
   * @param point1 The first crossing along the line's direction.
   * @param point2 The second crossing (equal to point1 if the line only touches a corner).
   * @return Whether the line meets the rectangle at all.
   */
  [[nodiscard]] bool getIntersectionPointsOfLineAndRectangle(const Vector2f& bottomLeft, const Vector2f& topRight,
    const Line& line, Vector2f& point1, Vector2f& point2);

  /** The same for integer coordinates; the crossings are truncated towards 0. */
  [[nodiscard]] bool getIntersectionPointsOfLineAndRectangle(const Vector2i& bottomLeft, const Vector2i& topRight,
    const Line& line, Vector2i& point1, Vector2i& point2);

  /**
   * Whether a point lies strictly left of the infinite line from start through end.
   */
  bool isPointLeftOfLine(const Vector2f& start, const Vector2f& end, const Vector2f& point);

  /**
   * The orthogonal projection of a point onto an infinite line.
   * @param base A point on the line.
   * @param dir The direction of the line (must have length 1).
   * @param point The point.
   */
  Vector2f getOrthogonalProjectionOfPointOnLine(const Vector2f& base, const Vector2f& dir, const Vector2f& point);
}
