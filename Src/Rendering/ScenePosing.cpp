/**
 * @file Rendering/ScenePosing.cpp
 */

#include "ScenePosing.h"
#include <cmath>

Pose3f ScenePosing::robot(const RenderScene& scene, int robot, float x, float y, float rotation, int phase)
{
  const RotationMatrix heading(AngleAxisf(rotation, Vector3f::UnitZ()));
  if(phase == SimRobotState::fallen)
  {
    // On its back: its frame (at hip height) about a torso's depth above the ground, its z along the heading's -x.
    const RotationMatrix back(AngleAxisf(-1.5707963f, Vector3f::UnitY()));
    return Pose3f(heading * back, Vector3f(x / 1000.f, y / 1000.f, 0.06f));
  }
  return Pose3f(heading, Vector3f(x / 1000.f, y / 1000.f, scene.robots[robot].height));
}

ScenePoses ScenePosing::fromWorld(const RenderScene& scene, const SimModel& model, const WorldState& state)
{
  ScenePoses poses;
  poses.robots.assign(scene.robots.size(), Pose3f());
  poses.robotVisible.assign(scene.robots.size(), false);
  for(int i = 0; i < state.robotCount && i < static_cast<int>(model.robots.size()); ++i)
  {
    const int r = scene.findRobot(model.robots[i].name, model.robots[i].team, model.robots[i].number);
    const SimRobotState& robot = state.robots[i];
    if(r < 0 || robot.phase == SimRobotState::offField)
      continue;
    poses.robots[r] = ScenePosing::robot(scene, r, robot.pose.translation.x(), robot.pose.translation.y(), robot.pose.rotation, robot.phase);
    poses.robotVisible[r] = true;
  }
  poses.ball = Pose3f(Vector3f(state.ball.position.x() / 1000.f, state.ball.position.y() / 1000.f, scene.ballHeight));
  return poses;
}

ScenePoses ScenePosing::fromLog(const RenderScene& scene, const MatchLogHeader& header, const MatchLogFrame& frame)
{
  ScenePoses poses;
  poses.robots.assign(scene.robots.size(), Pose3f());
  poses.robotVisible.assign(scene.robots.size(), false);
  for(std::size_t i = 0; i < header.robots.size() && i < frame.robots.size(); ++i)
  {
    const int r = scene.findRobot(header.robots[i].name, header.robots[i].team, header.robots[i].number);
    const MatchLogRobotFrame& robot = frame.robots[i];
    if(r < 0 || robot.phase == SimRobotState::offField)
      continue;
    poses.robots[r] = ScenePosing::robot(scene, r, robot.x, robot.y, robot.rotation, robot.phase);
    poses.robotVisible[r] = true;
  }
  poses.ball = Pose3f(Vector3f(frame.ballX / 1000.f, frame.ballY / 1000.f, scene.ballHeight));
  return poses;
}
