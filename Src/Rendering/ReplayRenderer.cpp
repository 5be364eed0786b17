/**
 * @file Rendering/ReplayRenderer.cpp
 */

#include "ReplayRenderer.h"
#include "ReplayOverlay.h"
#include "ScenePosing.h"
#include "Tools/Math/Angle.h"
#include <cmath>
#include <stdexcept>

ReplayRenderer::ReplayRenderer(const SceneModel& sceneModel, const FieldDimensions& field, const MatchLogHeader& header, const Options& options)
  : field(field), header(header), options(options), renderScene(RenderScene::build(sceneModel)),
    broadcast(field.xPosOpponentGroundLine / 1000.f, field.yPosLeftSideline / 1000.f)
{
  const std::string error = cameraError(renderScene, options.camera);
  if(!error.empty())
    throw std::runtime_error(error);
  if(options.camera != "broadcast" && options.camera != "top")
  {
    cameraRobot = renderScene.findRobot(options.camera);
    for(std::size_t i = 0; i < header.robots.size(); ++i)
      if(header.robots[i].name == options.camera)
        cameraLogRobot = static_cast<int>(i);
  }
  for(const MatchLogRobot& robot : header.robots)
    if(robot.team < 2 && teamColors[robot.team].empty())
      teamColors[robot.team] = robot.teamColor;
  context = std::make_unique<OffscreenContext>(options.width, options.height, options.samples);
  renderer = std::make_unique<SceneRenderer>(*context, renderScene);
}

std::string ReplayRenderer::cameraError(const RenderScene& scene, const std::string& camera)
{
  if(camera == "broadcast" || camera == "top")
    return "";
  const int robot = scene.findRobot(camera);
  if(robot >= 0 && scene.robots[robot].cameraSensor >= 0)
    return "";
  return "unknown camera '" + camera + "' (broadcast, top, or a robot of the scene with a Camera, e.g. robot1)";
}

CameraView ReplayRenderer::cameraFor(const MatchLogFrame& frame, float dt)
{
  if(options.camera == "top")
  {
    // The carpet's extent: the field with its border strip.
    const float halfLength = field.xPosOpponentFieldBorder / 1000.f, halfWidth = field.yPosLeftFieldBorder / 1000.f;
    return CameraView::topDown(halfLength > 0.f ? halfLength : 5.2f, halfWidth > 0.f ? halfWidth : 3.7f, options.width, options.height);
  }
  if(options.camera == "broadcast")
    return broadcast.update(Vector2f(frame.ballX / 1000.f, frame.ballY / 1000.f), dt, options.width, options.height);
  // A robot's camera: its pose, the head turned by the logged pan about the robot's z axis.
  const RenderScene::Robot& robot = renderScene.robots[cameraRobot];
  Pose3f pose = ScenePosing::robot(renderScene, cameraRobot, 0.f, 0.f, 0.f, 0);
  float headPan = 0.f;
  if(cameraLogRobot >= 0 && cameraLogRobot < static_cast<int>(frame.robots.size()))
  {
    const MatchLogRobotFrame& logged = frame.robots[cameraLogRobot];
    pose = ScenePosing::robot(renderScene, cameraRobot, logged.x, logged.y, logged.rotation, logged.phase);
    headPan = logged.headPan;
  }
  const Pose3f camera = pose * Pose3f(RotationMatrix(AngleAxisf(headPan, Vector3f::UnitZ()))) * robot.cameraLocal;
  return CameraView::sensor(camera, robot.cameraAngleX, robot.cameraAngleY, options.width, options.height);
}

MatchLogFrame ReplayRenderer::finite(const MatchLogFrame& frame)
{
  MatchLogFrame result = frame;
  if(std::isfinite(frame.ballX) && std::isfinite(frame.ballY))
  {
    lastFinite.ballX = frame.ballX;
    lastFinite.ballY = frame.ballY;
  }
  result.ballX = lastFinite.ballX;
  result.ballY = lastFinite.ballY;
  lastFinite.robots.resize(frame.robots.size());
  for(std::size_t i = 0; i < frame.robots.size(); ++i)
  {
    const MatchLogRobotFrame& robot = frame.robots[i];
    MatchLogRobotFrame& kept = lastFinite.robots[i];
    if(std::isfinite(robot.x) && std::isfinite(robot.y) && std::isfinite(robot.rotation) && std::isfinite(robot.headPan))
    {
      kept.x = robot.x;
      kept.y = robot.y;
      kept.rotation = robot.rotation;
      kept.headPan = robot.headPan;
    }
    result.robots[i].x = kept.x;
    result.robots[i].y = kept.y;
    result.robots[i].rotation = kept.rotation;
    result.robots[i].headPan = kept.headPan;
  }
  return result;
}

const cv::Mat& ReplayRenderer::render(const MatchLogFrame& logged, float dt, const MatchLogSearch* search)
{
  const MatchLogFrame frame = finite(logged);
  lastCamera = cameraFor(frame, dt);
  renderer->draw(lastCamera, ScenePosing::fromLog(renderScene, header, frame));
  cv::Mat& image = context->image();
  if(options.overlay)
    ReplayOverlay::draw(image, lastCamera, header, frame, teamColors, search);
  return image;
}

MatchLogFrame ReplayRenderer::interpolate(const MatchLogFrame& a, const MatchLogFrame& b, float t)
{
  MatchLogFrame frame = t < 0.5f ? a : b;
  const auto mix = [t](float x, float y) { return x + (y - x) * t; };
  frame.ballX = mix(a.ballX, b.ballX);
  frame.ballY = mix(a.ballY, b.ballY);
  for(std::size_t i = 0; i < frame.robots.size() && i < a.robots.size() && i < b.robots.size(); ++i)
  {
    if(a.robots[i].phase != b.robots[i].phase)
      continue; // a fall or a penalty: no sliding between the two
    frame.robots[i].x = mix(a.robots[i].x, b.robots[i].x);
    frame.robots[i].y = mix(a.robots[i].y, b.robots[i].y);
    frame.robots[i].rotation = a.robots[i].rotation + Angle::normalize(b.robots[i].rotation - a.robots[i].rotation) * t;
    frame.robots[i].headPan = mix(a.robots[i].headPan, b.robots[i].headPan);
  }
  return frame;
}
