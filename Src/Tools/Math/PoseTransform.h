/**
 * @file Tools/Math/PoseTransform.h
 *
 * A pose's rotation as sine and cosine, computed once and applied to many points: the same
 * result as Pose2f's operator* with a point (bit for bit in this host, whose Pose2f computes
 * c x - s y + t; within rounding in a B-Human tree), without a sine and a cosine per point.
 *
 * @author mcsda
 */

#pragma once

#include "Tools/Math/Pose2f.h"
#include <cmath>

struct PoseTransform
{
  explicit PoseTransform(const Pose2f& pose) : sine(std::sin(static_cast<float>(pose.rotation))), cosine(std::cos(static_cast<float>(pose.rotation))), translation(pose.translation)
  {}

  /** The transform of pose.inverse(), with the same arithmetic as Pose2f::inverse() (one sine and cosine for both). */
  static PoseTransform inverseOf(const Pose2f& pose)
  {
    const float rotation = -static_cast<float>(pose.rotation);
    const float sine = std::sin(rotation), cosine = std::cos(rotation);
    const Vector2f t = -pose.translation;
    return PoseTransform(sine, cosine, Vector2f(cosine * t.x() - sine * t.y(), sine * t.x() + cosine * t.y()));
  }

  /** pose * point */
  Vector2f operator*(const Vector2f& point) const
  {
    return Vector2f(cosine * point.x() - sine * point.y() + translation.x(), sine * point.x() + cosine * point.y() + translation.y());
  }

  /** The point rotated only (pose * point - pose.translation, computed without the translation). */
  Vector2f rotate(const Vector2f& point) const { return Vector2f(cosine * point.x() - sine * point.y(), sine * point.x() + cosine * point.y()); }

  PoseTransform(float sine, float cosine, const Vector2f& translation) : sine(sine), cosine(cosine), translation(translation) {}

  float sine;
  float cosine;
  Vector2f translation;
};
