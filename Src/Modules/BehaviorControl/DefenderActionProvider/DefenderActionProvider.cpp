/**
 * @file Modules/BehaviorControl/DefenderActionProvider/DefenderActionProvider.cpp
 *
 * @author mcsda
 */

#include "DefenderActionProvider.h"
#include "Tools/BehaviorControl/ClippedParameter.h"
#include <algorithm>

MAKE_MODULE(DefenderActionProvider, behaviorControl);

DefenderActionProvider::DefenderActionProvider()
{
  ClippedParameter::clip("DefenderActionProvider", "decisionPeriod", decisionPeriod, " ms", minDecisionPeriod, maxDecisionPeriod);
  ClippedParameter::clip("DefenderActionProvider", "ballSeenTimeout", ballSeenTimeout, " ms", 0);
}

DefenderFeatures DefenderActionProvider::features(const RobotPose& robotPose, const FieldBall& fieldBall, const BallModel& ballModel, bool useOwnBall)
{
  DefenderFeatures features;
  features.robot = robotPose.translation;
  features.ball = useOwnBall ? fieldBall.positionOnField : fieldBall.teamPositionOnField;
  features.ballVelocity = useOwnBall ? Vector2f(ballModel.estimate.velocity.rotated(robotPose.rotation)) : Vector2f::Zero();
  return features;
}

bool DefenderActionProvider::isDue(const DefenderAction& action, unsigned now, int decisionPeriod)
{
  return action.timeWhenDecided == 0 || now < action.timeWhenDecided || static_cast<int>(now - action.timeWhenDecided) >= decisionPeriod;
}

void DefenderActionProvider::update(DefenderAction& theDefenderAction)
{
  theDefenderAction.decisionPeriod = decisionPeriod;
  if(!isDue(theDefenderAction, theFrameInfo.time, decisionPeriod))
    return;
  const bool ownBall = theFieldBall.timeSinceBallWasSeen < ballSeenTimeout;
  theDefenderAction.features = features(theRobotPose, theFieldBall, theBallModel, ownBall);
  theDefenderAction.chosenAction = theDefenderPolicy.decide(theDefenderAction.features, ownGoal(theFieldDimensions));
  theDefenderAction.timeWhenDecided = std::max(1u, theFrameInfo.time);
}
