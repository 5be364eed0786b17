/**
 * @file RobotPose.h
 *
 * This file declares the representation of the robot's pose on the field.
 */

#pragma once

#include "Tools/Math/Pose2f.h"
#include "Tools/Streams/AutoStreamable.h"
#include <algorithm>
#include <cmath>

/**
 * @struct RobotPose
 * The estimated pose of the robot in field coordinates, with its quality.
 */
STREAMABLE_WITH_BASE(RobotPose, Pose2f,
{
  /** How good the estimate is. */
  ENUM(LocalizationQuality,
  {,
    superb, /**< One hypothesis, all deviations low. */
    okay, /**< Roughly right, but at least one deviation is high. */
    poor, /**< Several different hypotheses or very high deviations: do not rely on it. */
  });

  RobotPose() = default;
  RobotPose(const RobotPose& other) = default;
  RobotPose& operator=(const RobotPose& other) = default;

  /**
   * Sets the pose; the inverse pose is updated, everything else is kept.
   * @param other The new pose.
   * @return This object.
   */
  const RobotPose& operator=(const Pose2f& other);

  /** Updates the inverse pose after reading. */
  void onRead();

  /**
   * The inverse of the pose. Prefer the precomputed inversePose.
   * @return inversePose.
   */
  Pose2f inverse() const;

  /**
   * The larger of the standard deviations along the field axes.
   * @return The deviation (in mm).
   */
  float getTranslationalStandardDeviation() const
  {
    return std::sqrt(std::max(covariance(0, 0), covariance(1, 1)));
  }

  /**
   * The standard deviation along the field's x axis.
   * @return The deviation (in mm).
   */
  float getXAxisStandardDeviation() const
  {
    return std::sqrt(covariance(0, 0));
  }

  /**
   * The standard deviation along the field's y axis.
   * @return The deviation (in mm).
   */
  float getYAxisStandardDeviation() const
  {
    return std::sqrt(covariance(1, 1));
  }

  Pose2f inversePose, /**< The inverse of the pose, i.e. the transformation from field to robot coordinates. */

  (LocalizationQuality)(superb) quality, /**< The quality of the estimate. */
  (Matrix3f)(Matrix3f::Identity()) covariance, /**< The covariance of x, y and rotation. */
  (unsigned)(0) timestampLastJump, /**< When the estimate last changed abruptly (in ms). */
});

/** The pose as known by an external source of ground truth. */
STREAMABLE_WITH_BASE(GroundTruthRobotPose, RobotPose,
{
  using RobotPose::operator=,

  (unsigned)(0) timestamp, /**< When the pose was measured (in ms). */
});
