/**
 * @file Rendering/CameraView.h
 *
 * A camera for the renderer: view and projection matrices (OpenGL conventions, world in metres)
 * and the projection of world points into the image (pixels, top-down, x right). The three
 * cameras of the replays: a broadcast camera at the side of the field, a top-down orthographic
 * view of the whole carpet, and a robot's own Camera element (SimRobot's: it looks along its
 * x axis with z up, angleY is the vertical opening angle and the aspect ratio is
 * tan(angleX / 2) / tan(angleY / 2)).
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Math/Pose3f.h"

struct CameraView
{
  Matrix4f view = Matrix4f::Identity();
  Matrix4f projection = Matrix4f::Identity();
  Vector3f eye = Vector3f::Zero();
  int width = 1;
  int height = 1;

  /** Where a world point appears in the image (pixels from the top left); false if it is behind the camera. */
  bool project(const Vector3f& world, Vector2f& pixel) const;

  /** Looking from eye at target, up being as near to up as possible; fovy: vertical opening angle (rad). */
  static CameraView lookAt(const Vector3f& eye, const Vector3f& target, const Vector3f& up, float fovy, int width, int height);

  /** Straight down on the rectangle of these half sizes around the origin (m), x to the right, y up; the whole rectangle in sight. */
  static CameraView topDown(float halfLength, float halfWidth, int width, int height);

  /** A SimRobot camera at this world pose (looking along its x axis, z up) with these opening angles (rad). */
  static CameraView sensor(const Pose3f& pose, float angleX, float angleY, int width, int height);
};

/**
 * The broadcast camera: on the side of the field (the first team's right, at y < 0), high up,
 * looking at the ball; it follows the ball's x smoothly (a critically damped spring) and stays
 * within the field's length.
 */
class BroadcastCamera
{
public:
  BroadcastCamera(float fieldHalfLength, float fieldHalfWidth) : halfLength(fieldHalfLength), halfWidth(fieldHalfWidth) {}

  /** Moves on by dt seconds towards the ball (m); the first call jumps there. */
  CameraView update(const Vector2f& ball, float dt, int width, int height);

private:
  float halfLength;
  float halfWidth;
  bool started = false;
  float x = 0.f; /**< The point looked at along the field, m. */
  float speed = 0.f; /**< m/s */
};
