/**
 * @file Simulation/World/SimParameters.cpp
 *
 * The ranges of the simulation's parameters.
 */

#include "SimParameters.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Math/Constants.h"
#include "Tools/Streams/ParameterRules.h"

namespace SimParameterRules
{
  void check(ParameterRules& rules, const SimRobotParameters& robot)
  {
    const SimWalkParameters& walk = robot.walk;
    rules.positive("walk.maxForward", walk.maxForward);
    rules.positive("walk.maxBackward", walk.maxBackward);
    rules.positive("walk.maxSideways", walk.maxSideways);
    rules.positive("walk.maxTurn", walk.maxTurn);
    rules.positive("walk.acceleration", walk.acceleration);
    rules.positive("walk.turnAcceleration", walk.turnAcceleration);
    rules.positive("walk.positionGain", walk.positionGain);
    rules.positive("walk.rotationGain", walk.rotationGain);
    rules.nonNegative("walk.speedNoise", walk.speedNoise);
    rules.positive("radius", robot.radius);
    rules.within("ballRestitution", robot.ballRestitution, 0., 1.);
    rules.nonNegative("kickPositionTolerance", robot.kickPositionTolerance);
    rules.within("kickAngleTolerance", robot.kickAngleTolerance, 0., pi);
    rules.nonNegative("kickReach", robot.kickReach);
    rules.nonNegative("kickSpeedNoise", robot.kickSpeedNoise);
    rules.nonNegative("kickDirectionNoise", robot.kickDirectionNoise);
    for(std::size_t i = 0; i < robot.kicks.size(); ++i)
    {
      const SimKick& kick = robot.kicks[i];
      const std::string name = "kicks." + std::string(TypeRegistry::getEnumName(static_cast<KickInfo::KickType>(i))) + ".";
      rules.nonNegative(name + "minSpeed", kick.minSpeed);
      rules.atLeast(name + "maxSpeed", kick.maxSpeed, kick.minSpeed);
      rules.within(name + "duration", kick.duration, 1, maxDuration);
      rules.within(name + "contactTime", kick.contactTime, 0, kick.duration);
    }
    rules.nonNegative("fallSpeed", robot.fallSpeed);
    rules.within("fallProbability", robot.fallProbability, 0., 1.);
    rules.within("getUpDuration", robot.getUpDuration, 0, maxDuration);
  }

  void check(ParameterRules& rules, const SimRefereeParameters& referee, const FieldDimensions& field)
  {
    rules.within("halfDuration", referee.halfDuration, 1, maxDuration);
    rules.within("initialDuration", referee.initialDuration, 0, maxDuration);
    rules.within("readyDuration", referee.readyDuration, 0, maxDuration);
    rules.within("setDuration", referee.setDuration, 0, maxDuration);
    rules.within("setPlayDuration", referee.setPlayDuration, 0, maxDuration);
    rules.nonNegative("setPlayDistance", referee.setPlayDistance);
    rules.within("kickOffDefenderWait", referee.kickOffDefenderWait, 0, maxDuration);
    rules.nonNegative("leavingFieldMargin", referee.leavingFieldMargin);
    rules.within("penaltyDuration", referee.penaltyDuration, 0, maxDuration);
    for(std::size_t i = 0; i < referee.placements.size(); ++i)
    {
      const std::string name = "placements[" + std::to_string(i) + "].";
      rules.within(name + "x", referee.placements[i].x(), field.xPosOwnGroundLine, field.xPosOpponentGroundLine);
      rules.within(name + "y", referee.placements[i].y(), field.yPosRightSideline, field.yPosLeftSideline);
    }
  }

  void check(ParameterRules& rules, const SimPerceptionParameters& perception)
  {
    rules.nonNegative("ballMaxDistance", perception.ballMaxDistance);
    rules.within("ballHalfFieldOfView", perception.ballHalfFieldOfView, 0., pi);
    rules.within("maxHeadPan", perception.maxHeadPan, 0., pi);
    rules.positive("headPanSpeed", perception.headPanSpeed);
    rules.nonNegative("ballNoise", perception.ballNoise);
    rules.nonNegative("ballNoisePerDistance", perception.ballNoisePerDistance);
    rules.nonNegative("ballVelocityNoise", perception.ballVelocityNoise);
    rules.within("ballLatency", perception.ballLatency, 0, 60000);
    rules.nonNegative("poseNoise", perception.poseNoise);
    rules.nonNegative("rotationNoise", perception.rotationNoise);
    rules.nonNegative("obstacleMaxDistance", perception.obstacleMaxDistance);
    rules.nonNegative("obstacleTeamDistance", perception.obstacleTeamDistance);
    rules.nonNegative("obstacleNoise", perception.obstacleNoise);
    rules.positive("noiseTimeConstant", perception.noiseTimeConstant);
    rules.within("teamMessageInterval", perception.teamMessageInterval, 1, maxDuration);
    rules.within("teamMessageDelay", perception.teamMessageDelay, 0, maxDuration);
    rules.within("teamMessageDropRate", perception.teamMessageDropRate, 0., 1.);
  }

  void check(ParameterRules& rules, const SimMatchParameters& match)
  {
    rules.within("stepDuration", match.stepDuration, 1, 1000);
    rules.within("behaviorRate", match.behaviorRate, 1, 1000);
    rules.within("rewardSamplePeriod", match.rewardSamplePeriod, 1, maxDuration);
    rules.within("firstTeamNumber", match.firstTeamNumber, 1, 255);
    rules.within("secondTeamNumber", match.secondTeamNumber, 1, 255);
    if(match.secondTeamNumber == match.firstTeamNumber)
      rules.broken("secondTeamNumber", match.secondTeamNumber, "other than firstTeamNumber");
  }
}
