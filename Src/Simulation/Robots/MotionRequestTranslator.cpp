/**
 * @file Simulation/Robots/MotionRequestTranslator.cpp
 */

#include "MotionRequestTranslator.h"
#include <algorithm>
#include <cmath>

SimMotionCommand MotionRequestTranslator::translate(const SimModel& model, const MotionRequest& request, const Pose2f& truePose)
{
  SimMotionCommand command;
  const SimWalkParameters& walk = model.robot.walk;
  switch(request.motion)
  {
    case MotionRequest::walkAtAbsoluteSpeed:
      command.type = SimMotionCommand::walkAtSpeed;
      command.speed = request.walkSpeed;
      break;
    case MotionRequest::walkAtRelativeSpeed:
    {
      command.type = SimMotionCommand::walkAtSpeed;
      const Vector2f& ratio = request.walkSpeed.translation;
      command.speed = Pose2f(request.walkSpeed.rotation * walk.maxTurn, ratio.x() * (ratio.x() >= 0.f ? walk.maxForward : walk.maxBackward), ratio.y() * walk.maxSideways);
      break;
    }
    case MotionRequest::walkToPose:
      command.type = SimMotionCommand::walkToPose;
      command.target = truePose * request.walkTarget;
      command.speed = request.walkSpeed;
      break;
    case MotionRequest::walkToBallAndKick:
    case MotionRequest::dribble:
      command.type = request.motion == MotionRequest::dribble ? SimMotionCommand::dribble : SimMotionCommand::walkToBallAndKick;
      command.ball = truePose * request.ballEstimate.position;
      command.direction = Angle::normalize(truePose.rotation + request.targetDirection);
      command.precision = std::max(std::abs(static_cast<float>(request.directionPrecision.min)), std::abs(static_cast<float>(request.directionPrecision.max)));
      command.kickType = request.kickType;
      command.kickPower = request.kickPower;
      command.speed = request.walkSpeed;
      break;
    case MotionRequest::playDead:
      command.type = SimMotionCommand::playDead;
      break;
    default: // stand, getUp (the simulated robot gets up by itself), keyframe motions, replayWalk
      command.type = SimMotionCommand::stand;
      break;
  }
  return command;
}

float MotionRequestTranslator::headPan(const SimModel& model, const HeadMotionRequest& request)
{
  float pan = request.pan;
  if(request.mode == HeadMotionRequest::targetMode || request.mode == HeadMotionRequest::targetOnGroundMode)
    pan = request.target.head<2>().squaredNorm() > 1.f ? std::atan2(request.target.y(), request.target.x()) : 0.f;
  const float limit = model.perception.maxHeadPan;
  return std::clamp(pan, -limit, limit);
}
