/**
 * @file FieldDimensions.h
 *
 * This file declares a representation of the dimensions of the field: the positions of its
 * lines, goals and borders, the lines themselves, and the corners they form.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Math/Pose2f.h"
#include "Tools/Range.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/Enum.h"
#include "Tools/Streams/EnumIndexedArray.h"
#include <random>
#include <vector>

/**
 * @struct SimpleFieldDimensions
 * The positions of the field's lines and borders and its other dimensions (all in mm, x
 * towards the opponent goal, y to the left, origin at the center).
 */
STREAMABLE(SimpleFieldDimensions,
{,
  (float)(0.f) xPosOpponentFieldBorder, /**< The far end of the carpet. */
  (float)(0.f) xPosOpponentGoal, /**< The back of the opponent goal. */
  (float)(0.f) xPosOpponentGoalPost, /**< The center of the opponent goal posts. */
  (float)(0.f) xPosOpponentGroundLine, /**< The middle of the opponent goal line. */
  (float)(0.f) xPosOpponentPenaltyArea, /**< The middle of the front line of the opponent penalty area. */
  (float)(0.f) xPosOpponentPenaltyMark, /**< The middle of the opponent penalty mark. */
  (float)(0.f) xPosPenaltyStrikerStartPosition, /**< Where the penalty striker starts. */
  (float)(0.f) xPosHalfWayLine, /**< The middle of the halfway line. */
  (float)(0.f) xPosOwnPenaltyArea, /**< The middle of the front line of the own penalty area. */
  (float)(0.f) xPosOwnPenaltyMark, /**< The middle of the own penalty mark. */
  (float)(0.f) xPosOwnGroundLine, /**< The middle of the own goal line. */
  (float)(0.f) xPosOwnGoalPost, /**< The center of the own goal posts. */
  (float)(0.f) xPosOwnGoal, /**< The back of the own goal. */
  (float)(0.f) xPosOwnFieldBorder, /**< The near end of the carpet. */
  (float)(0.f) xPosOpponentGoalArea, /**< The middle of the front line of the opponent goal area. */
  (float)(0.f) xPosOwnGoalArea, /**< The middle of the front line of the own goal area. */

  (float)(0.f) yPosLeftFieldBorder, /**< The left end of the carpet. */
  (float)(0.f) yPosLeftSideline, /**< The middle of the left sideline. */
  (float)(0.f) yPosLeftPenaltyArea, /**< The middle of the left line of the penalty areas. */
  (float)(0.f) yPosLeftGoal, /**< The center of the left goal posts. */
  (float)(0.f) yPosCenterGoal, /**< The center of the goals. */
  (float)(0.f) yPosRightGoal, /**< The center of the right goal posts. */
  (float)(0.f) yPosRightPenaltyArea, /**< The middle of the right line of the penalty areas. */
  (float)(0.f) yPosRightSideline, /**< The middle of the right sideline. */
  (float)(0.f) yPosRightFieldBorder, /**< The right end of the carpet. */
  (float)(0.f) yPosLeftGoalArea, /**< The middle of the left line of the goal areas. */
  (float)(0.f) yPosRightGoalArea, /**< The middle of the right line of the goal areas. */

  (float)(0.f) fieldLinesWidth, /**< The width of the field lines. */
  (float)(0.f) centerCircleRadius, /**< The radius of the center circle (to the middle of its line). */
  (float)(0.f) goalPostRadius, /**< The radius of the goal posts. */
  (float)(0.f) crossBarRadius, /**< The radius of the cross bars. */
  (float)(0.f) goalHeight, /**< The height of the goals. */
  (float)(0.f) penaltyMarkSize, /**< The length (and width) of the penalty marks. */
});

/**
 * @struct FieldDimensions
 * The dimensions of the field with its lines and corners, read from fieldDimensions.cfg, in
 * which a number may be the name of a dimension read before, optionally negated.
 */
struct FieldDimensions : public SimpleFieldDimensions
{
  /** A collection of line segments. */
  struct LinesTable
  {
    /** A line segment. */
    STREAMABLE(Line,
    {
      bool isPartOfCircle = false, /**< Whether the segment approximates a part of a circle. */

      (Vector2f)(Vector2f::Zero()) from, /**< The start. */
      (Vector2f)(Vector2f::Zero()) to, /**< The end. */
    });

    /** A circle that is approximated by line segments. */
    STREAMABLE(Circle,
    {,
      (Vector2f)(Vector2f::Zero()) center, /**< The center. */
      (float)(0.f) radius, /**< The radius. */
      (int)(0) numOfSegments, /**< The number of segments of the whole circle. */
    });

    std::vector<Line> lines; /**< The segments. */

    /**
     * Adds the segment from a pose along its rotation.
     * @param p The start and direction.
     * @param l The length.
     */
    void push(const Pose2f& p, float l, bool isPartOfCircle = false);

    /** Adds the segment from s to e. */
    void push(const Vector2f& s, const Vector2f& e, bool isPartOfCircle = false);

    /** Adds numOfSegments segments approximating a circle. */
    void pushCircle(const Vector2f& center, float radius, int numOfSegments);
  };

  /** A rectangle given by its ranges along the axes. */
  STREAMABLE(Boundary,
  {
    /** Enlarges the boundary so that it contains a point. */
    void add(const Vector2f& p)
    {
      x.add(p.x());
      y.add(p.y());
}

/** Whether a point lies inside (borders included). */
bool
isInside(const Vector2f& p) const
{
  return x.isInside(p.x()) && y.isInside(p.y());
}

/** Whether nothing was added yet. */
bool isEmpty() const
{
  return x.min > x.max || y.min > y.max;
}

/** Moves a point to the nearest point inside. */
void clip(Vector2f& p) const
{
  x.clamp(p.x());
  y.clamp(p.y());
}
,

  (Rangef)x, /**< The range along the x axis. */
  (Rangef)y, /**< The range along the y axis. */
});

/** The kinds of corners the field lines form (the number is the direction of the opening). */
ENUM(CornerClass,
  {,
    xCorner,
    tCorner0,
    tCorner90,
    tCorner180,
    tCorner270,
    lCorner0,
    lCorner90,
    lCorner180,
    lCorner270,
  });
static const int numOfCornerClasses = numOfCornerClasss;

Boundary boundary; /**< The carpet (computed from the field borders). */
LinesTable fieldLines; /**< The field lines including the segments of the center circle. */
LinesTable goalFrameLines; /**< The parts of the goal frames that are on the ground. */
LinesTable fieldLinesWithGoalFrame; /**< fieldLines and goalFrameLines. */
ENUM_INDEXED_ARRAY(std::vector<Vector2f>, CornerClass)
corners; /**< All corners of each class. */

/**
   * Reads fieldDimensions.cfg from the configuration search path.
   * @throws ConfigError if the file is missing or has errors (file:line: message).
   */
void load();

/** Whether a point is on the carpet (borders included). */
bool isInsideCarpet(const Vector2f& p) const
{
  return p.x() <= xPosOpponentFieldBorder && p.x() >= xPosOwnFieldBorder && p.y() <= yPosLeftFieldBorder && p.y() >= yPosRightFieldBorder;
}

/**
   * Moves a point onto the carpet.
   * @param v The point.
   * @return How far it was moved.
   */
float clipToCarpet(Vector2f& v) const;

/** Whether a point is inside the field lines (lines included). */
bool isInsideField(const Vector2f& p) const
{
  return p.x() <= xPosOpponentGroundLine && p.x() >= xPosOwnGroundLine && p.y() <= yPosLeftSideline && p.y() >= yPosRightSideline;
}

/** Whether a point is inside the own half of the field (lines included). */
bool isInsideOwnHalf(const Vector2f& p) const
{
  return p.x() <= xPosHalfWayLine && p.x() >= xPosOwnGroundLine && p.y() <= yPosLeftSideline && p.y() >= yPosRightSideline;
}

/**
   * Moves a point into the field lines.
   * @param v The point.
   * @return How far it was moved.
   */
float clipToField(Vector2f& v) const;

/** A random pose inside the field lines (thread-local random engine). */
Pose2f randomPoseOnField() const;

/** A random pose inside the field lines drawn from a given engine (reproducible). */
Pose2f randomPoseOnField(std::mt19937& generator) const;

/** A random pose on the carpet (thread-local random engine). */
Pose2f randomPoseOnCarpet() const;

/** A random pose on the carpet drawn from a given engine (reproducible). */
Pose2f randomPoseOnCarpet(std::mt19937& generator) const;

/**
   * Streams the dimensions, the straight field lines, the goal frame lines, the center circle and
   * the corners. After reading, the derived tables and the boundary are rebuilt.
   */
void serialize(In* in, Out* out) override;

private:
LinesTable straightFieldLines; /**< The field lines as read. */
LinesTable::Circle centerCircle; /**< The center circle as read. */
}
;
