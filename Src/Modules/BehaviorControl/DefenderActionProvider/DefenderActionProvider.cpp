/**
 * @file Modules/BehaviorControl/DefenderActionProvider/DefenderActionProvider.cpp
 *
 * @author mcsda
 */

#include "DefenderActionProvider.h"
#include "Tools/Debugging/Debugging.h"
#include <algorithm>

MAKE_MODULE(DefenderActionProvider, behaviorControl);

DefenderActionProvider::DefenderActionProvider()
{
  if(decisionPeriod < minDecisionPeriod || decisionPeriod > maxDecisionPeriod)
  {
    const int clipped = std::clamp(decisionPeriod, minDecisionPeriod, maxDecisionPeriod);
    OUTPUT_ERROR("DefenderActionProvider: decisionPeriod = " << decisionPeriod << " must be within [" << minDecisionPeriod << ", " << maxDecisionPeriod << "] ms; using " << clipped);
    decisionPeriod = clipped;
  }
  if(ballSeenTimeout < 0)
  {
    OUTPUT_ERROR("DefenderActionProvider: ballSeenTimeout = " << ballSeenTimeout << " must be >= 0 ms; using 0");
    ballSeenTimeout = 0;
  }
}

DefenderFeatures DefenderActionProvider::features(const RobotPose& robotPose, const FieldBall& fieldBall, const BallModel& ballModel, bool useOwnBall)
{
  DefenderFeatures features;
  features.robot = robotPose.translation;
  features.ball = useOwnBall ? fieldBall.positionOnField : fieldBall.teamPositionOnField;
  features.ballVelocity = useOwnBall ? Vector2f(ballModel.estimate.velocity.rotated(robotPose.rotation)) : Vector2f::Zero();
  return features;
}

void DefenderActionProvider::update(DefenderAction& theDefenderAction)
{
  theDefenderAction.decisionPeriod = decisionPeriod;
  const bool due = theDefenderAction.timeWhenDecided == 0 || theFrameInfo.time < theDefenderAction.timeWhenDecided ||
    static_cast<int>(theFrameInfo.time - theDefenderAction.timeWhenDecided) >= decisionPeriod;
  if(!due)
    return;
  const bool ownBall = theFieldBall.timeSinceBallWasSeen < ballSeenTimeout;
  theDefenderAction.features = features(theRobotPose, theFieldBall, theBallModel, ownBall);
  theDefenderAction.chosenAction = theDefenderPolicy.decide(theDefenderAction.features);
  theDefenderAction.timeWhenDecided = std::max(1u, theFrameInfo.time);
}
