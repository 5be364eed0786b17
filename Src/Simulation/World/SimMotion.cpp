/**
 * @file Simulation/World/SimMotion.cpp
 */

#include "SimMotion.h"
#include "Tools/Math/BHMath.h"
#include <algorithm>
#include <cmath>

namespace
{
  /** Moves value towards target by at most maxChange. */
  float approach(float value, float target, float maxChange)
  {
    return value + std::clamp(target - value, -maxChange, maxChange);
  }

  /** The robot-frame speed that walks towards a world pose, within ratios of the limits. */
  Pose2f speedTowards(const SimWalkParameters& walk, const Pose2f& pose, const Pose2f& target, const Pose2f& ratios)
  {
    const Pose2f relative = pose.inverse() * target;
    const Pose2f wanted(Angle::normalize(relative.rotation) * walk.rotationGain, relative.translation * walk.positionGain);
    return SimMotion::clipToLimits(walk, wanted, ratios);
  }

  /** Where to walk to kick: the kick pose, or first a point behind the ball if the robot is in front of it. */
  Pose2f approachTarget(const SimModel& model, const SimRobotState& robot, const Pose2f& kickPose, const Vector2f& ball, float direction)
  {
    const Vector2f forward(std::cos(direction), std::sin(direction));
    const Vector2f fromBall = robot.pose.translation - ball;
    const float behind = -fromBall.dot(forward); // > 0: the robot is behind the ball
    const float clearance = model.robot.radius + model.ballRadius + 100.f;
    if(behind > 0.f || fromBall.norm() > 3.f * clearance)
      return kickPose;
    // Go around the ball on the side the robot is on.
    const Vector2f side(-forward.y(), forward.x());
    const float sign = fromBall.dot(side) >= 0.f ? 1.f : -1.f;
    return Pose2f(direction, ball - forward * clearance + side * sign * clearance);
  }

  void startKick(const SimModel& model, SimRobotState& robot, unsigned now, KickInfo::KickType kickType, float power, SimRandom& random)
  {
    const SimKick& kick = model.robot.kicks[kickType];
    robot.phase = SimRobotState::kicking;
    robot.phaseEnd = now + static_cast<unsigned>(std::max(1, kick.duration));
    robot.kickContact = now + static_cast<unsigned>(std::clamp(kick.contactTime, 1, std::max(1, kick.duration)));
    robot.kickType = kickType;
    const float speed = kick.minSpeed + std::clamp(power, 0.f, 1.f) * (kick.maxSpeed - kick.minSpeed);
    robot.kickSpeed = std::max(0.f, speed * (1.f + random.normal(model.robot.kickSpeedNoise)));
    robot.kickDirection = robot.pose.rotation + kick.direction + random.normal(model.robot.kickDirectionNoise);
    robot.speed = Pose2f();
  }
}

Pose2f SimMotion::clipToLimits(const SimWalkParameters& walk, const Pose2f& speed, const Pose2f& ratios)
{
  const float maxX = (speed.translation.x() >= 0.f ? walk.maxForward : walk.maxBackward) * std::clamp(std::abs(ratios.translation.x()), 0.f, 1.f);
  const float maxY = walk.maxSideways * std::clamp(std::abs(ratios.translation.y()), 0.f, 1.f);
  const float maxTurn = walk.maxTurn * std::clamp(std::abs(ratios.rotation), 0.f, 1.f);
  Vector2f translation = speed.translation;
  const float ellipse = (maxX > 0.f ? sqr(translation.x() / maxX) : (translation.x() != 0.f ? 1e9f : 0.f)) +
    (maxY > 0.f ? sqr(translation.y() / maxY) : (translation.y() != 0.f ? 1e9f : 0.f));
  if(ellipse > 1.f)
  {
    if(maxX <= 0.f)
      translation.x() = 0.f;
    if(maxY <= 0.f)
      translation.y() = 0.f;
    const float rest = (maxX > 0.f ? sqr(translation.x() / maxX) : 0.f) + (maxY > 0.f ? sqr(translation.y() / maxY) : 0.f);
    if(rest > 1.f)
      translation /= std::sqrt(rest);
  }
  return Pose2f(std::clamp(static_cast<float>(speed.rotation), -maxTurn, maxTurn), translation);
}

Pose2f SimMotion::kickPose(const SimModel& model, const Vector2f& ball, float direction, KickInfo::KickType kickType)
{
  const SimKick& kick = model.robot.kicks[kickType];
  const float rotation = Angle::normalize(direction - kick.direction);
  return Pose2f(rotation, ball - kick.ballOffset.rotated(rotation));
}

void SimMotion::step(const SimModel& model, WorldState& state, int index, float dt, std::vector<SimEvent>* events)
{
  SimRobotState& robot = state.robots[index];
  const SimWalkParameters& walk = model.robot.walk;
  const unsigned now = state.time;
  Pose2f wanted; // robot frame

  switch(robot.phase)
  {
    case SimRobotState::offField:
      robot.velocity = Vector2f::Zero();
      return;
    case SimRobotState::fallen:
      robot.speed = Pose2f();
      robot.velocity = Vector2f::Zero();
      if(now >= robot.phaseEnd)
        robot.phase = SimRobotState::standing;
      return;
    case SimRobotState::kicking:
      if(robot.kickContact && now >= robot.kickContact)
      {
        robot.kickContact = 0;
        const Vector2f foot = robot.pose * model.robot.kicks[robot.kickType].ballOffset;
        if((state.ball.position - foot).norm() <= model.robot.kickReach)
        {
          state.ball.velocity = Vector2f(std::cos(robot.kickDirection), std::sin(robot.kickDirection)) * robot.kickSpeed;
          state.ball.lastTouch = index;
          state.ball.lastTouchTime = now;
          state.ball.lastContact[index] = now + 1; // the kick is the touch; no second one for the same contact
          if(events)
            events->push_back({SimEvent::kick, now, index, model.robots[index].team, static_cast<int>(robot.kickType), state.ball.position});
        }
      }
      if(now >= robot.phaseEnd)
      {
        robot.phase = SimRobotState::standing;
        robot.lastKickTimestamp = now;
        robot.lastKickType = robot.kickType;
      }
      robot.velocity = Vector2f::Zero();
      return;
    default:
      break;
  }

  const SimMotionCommand& command = robot.command;
  const Pose2f fullRatios(1.f, 1.f, 1.f);
  switch(command.type)
  {
    case SimMotionCommand::walkAtSpeed:
      wanted = clipToLimits(walk, command.speed, fullRatios);
      break;
    case SimMotionCommand::walkToPose:
      wanted = speedTowards(walk, robot.pose, command.target, command.speed);
      break;
    case SimMotionCommand::walkToBallAndKick:
    {
      const Pose2f target = kickPose(model, command.ball, command.direction, command.kickType);
      const float tolerance = std::max(static_cast<float>(model.robot.kickAngleTolerance), command.precision);
      if((robot.pose.translation - target.translation).norm() < model.robot.kickPositionTolerance &&
        std::abs(Angle::normalize(robot.pose.rotation - target.rotation)) < tolerance)
      {
        startKick(model, robot, now, command.kickType, command.kickPower, state.random);
        robot.velocity = Vector2f::Zero();
        return;
      }
      wanted = speedTowards(walk, robot.pose, approachTarget(model, robot, target, command.ball, command.direction), command.speed);
      break;
    }
    case SimMotionCommand::dribble:
    {
      // Walk through the ball along the direction: behind it first, then straight on.
      const Vector2f forward(std::cos(command.direction), std::sin(command.direction));
      const Pose2f behindBall(command.direction, command.ball - forward * (model.robot.radius + model.ballRadius - 20.f));
      const bool aligned = (robot.pose.translation - behindBall.translation).norm() < 80.f;
      const Pose2f target = aligned ? Pose2f(command.direction, command.ball + forward * 300.f) : approachTarget(model, robot, behindBall, command.ball, command.direction);
      wanted = speedTowards(walk, robot.pose, target, command.speed);
      break;
    }
    default: // stand, playDead
      wanted = Pose2f();
      break;
  }

  wanted.translation *= robot.speedFactor;
  robot.speed.translation.x() = approach(robot.speed.translation.x(), wanted.translation.x(), walk.acceleration * dt);
  robot.speed.translation.y() = approach(robot.speed.translation.y(), wanted.translation.y(), walk.acceleration * dt);
  robot.speed.rotation = approach(robot.speed.rotation, wanted.rotation, walk.turnAcceleration * dt);
  const Vector2f move = robot.speed.translation.rotated(robot.pose.rotation) * dt;
  robot.pose.translation += move;
  robot.pose.rotation = Angle::normalize(robot.pose.rotation + robot.speed.rotation * dt);
  robot.velocity = move / dt;
  const bool moving = robot.speed.translation.squaredNorm() > 1.f || std::abs(robot.speed.rotation) > 0.01f;
  robot.phase = moving ? SimRobotState::walking : SimRobotState::standing;
}
