/**
 * @file Rendering/CameraView.cpp
 */

#include "CameraView.h"
#include <algorithm>
#include <cmath>

namespace
{
  Matrix4f perspective(float fovy, float aspect, float nearPlane, float farPlane)
  {
    const float f = 1.f / std::tan(fovy / 2.f);
    Matrix4f m = Matrix4f::Zero();
    m(0, 0) = f / aspect;
    m(1, 1) = f;
    m(2, 2) = (farPlane + nearPlane) / (nearPlane - farPlane);
    m(2, 3) = 2.f * farPlane * nearPlane / (nearPlane - farPlane);
    m(3, 2) = -1.f;
    return m;
  }

  /** The view matrix of a camera whose image x, y and viewing direction are these world axes. */
  Matrix4f viewMatrix(const Vector3f& eye, const Vector3f& right, const Vector3f& up, const Vector3f& forward)
  {
    Matrix4f m = Matrix4f::Identity();
    m.block<1, 3>(0, 0) = right.transpose();
    m.block<1, 3>(1, 0) = up.transpose();
    m.block<1, 3>(2, 0) = -forward.transpose();
    m(0, 3) = -right.dot(eye);
    m(1, 3) = -up.dot(eye);
    m(2, 3) = forward.dot(eye);
    return m;
  }
}

bool CameraView::project(const Vector3f& world, Vector2f& pixel) const
{
  const Vector4f clip = projection * view * Vector4f(world.x(), world.y(), world.z(), 1.f);
  if(clip.w() <= 0.f)
    return false;
  const float x = clip.x() / clip.w(), y = clip.y() / clip.w();
  pixel = Vector2f((x + 1.f) / 2.f * static_cast<float>(width), (1.f - y) / 2.f * static_cast<float>(height));
  return true;
}

CameraView CameraView::lookAt(const Vector3f& eye, const Vector3f& target, const Vector3f& up, float fovy, int width, int height)
{
  CameraView camera;
  camera.eye = eye;
  camera.width = width;
  camera.height = height;
  const Vector3f forward = (target - eye).normalized();
  const Vector3f right = forward.cross(up).normalized();
  camera.view = viewMatrix(eye, right, right.cross(forward), forward);
  camera.projection = perspective(fovy, static_cast<float>(width) / static_cast<float>(height), 0.05f, 60.f);
  return camera;
}

CameraView CameraView::topDown(float halfLength, float halfWidth, int width, int height)
{
  CameraView camera;
  camera.width = width;
  camera.height = height;
  camera.eye = Vector3f(0.f, 0.f, 20.f);
  camera.view = viewMatrix(camera.eye, Vector3f::UnitX(), Vector3f::UnitY(), -Vector3f::UnitZ());
  // The whole rectangle in sight, the image's aspect ratio kept.
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const float halfX = std::max(halfLength, halfWidth * aspect), halfY = halfX / aspect;
  Matrix4f m = Matrix4f::Identity();
  m(0, 0) = 1.f / halfX;
  m(1, 1) = 1.f / halfY;
  const float nearPlane = 0.1f, farPlane = 40.f;
  m(2, 2) = -2.f / (farPlane - nearPlane);
  m(2, 3) = -(farPlane + nearPlane) / (farPlane - nearPlane);
  camera.projection = m;
  return camera;
}

CameraView CameraView::sensor(const Pose3f& pose, float angleX, float angleY, int width, int height)
{
  CameraView camera;
  camera.width = width;
  camera.height = height;
  camera.eye = pose.translation;
  const Vector3f forward = pose.rotation * Vector3f::UnitX(), up = pose.rotation * Vector3f::UnitZ();
  camera.view = viewMatrix(camera.eye, forward.cross(up), up, forward);
  const float aspect = std::tan(angleX / 2.f) / std::tan(angleY / 2.f);
  camera.projection = perspective(angleY, aspect, 0.01f, 60.f);
  return camera;
}

CameraView BroadcastCamera::update(const Vector2f& ball, float dt, int width, int height)
{
  const float limit = halfLength * 0.55f;
  const float target = std::clamp(ball.x(), -limit, limit);
  if(!started)
  {
    started = true;
    x = target;
    speed = 0.f;
  }
  else
  {
    // A critically damped spring with a time constant of 0.8 s.
    const float omega = 1.f / 0.8f;
    const float step = std::min(dt, 0.1f);
    const float acceleration = omega * omega * (target - x) - 2.f * omega * speed;
    speed += acceleration * step;
    x += speed * step;
  }
  // High up at the side, moving along the sideline with the point it follows (the sidelines stay level).
  const Vector3f lookedAt(x, -0.3f, 0.f);
  const Vector3f eye(x, -halfWidth - 6.f, 5.5f);
  return CameraView::lookAt(eye, lookedAt, Vector3f::UnitZ(), 36.f * 3.14159265f / 180.f, width, height);
}
