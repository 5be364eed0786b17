/**
 * @file Modules/BehaviorControl/BaselineTeamBehaviorControl/BaselineTeamBehaviorControl.cpp
 *
 * Implementation of the baseline role assignment.
 */

#include "BaselineTeamBehaviorControl.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Module/ParameterRulesRegistry.h"
#include <algorithm>

MAKE_MODULE(BaselineTeamBehaviorControl, behaviorControl);

MAKE_PARAMETER_RULES(BaselineTeamBehaviorControl, BaselineTeamBehaviorControlModule::Parameters, parameters, rules)
{
  rules.nonNegative("hysteresis", parameters.hysteresis);
  rules.nonNegative("ballSeenTimeout", parameters.ballSeenTimeout);
  rules.nonNegative("unknownBallDistance", parameters.unknownBallDistance);
}

void BaselineTeamBehaviorControl::update(TeamBehaviorStatus& teamBehaviorStatus)
{
  const PlayerRole::RoleType previousRole = teamBehaviorStatus.role.role;
  teamBehaviorStatus.teamActivity = TeamBehaviorStatus::noTeam;
  teamBehaviorStatus.role = PlayerRole();

  // The active field players: the robot itself (unless penalised) and its active teammates.
  const bool active = theRobotInfo.penalty == PENALTY_NONE;
  candidates.clear();
  fieldPlayers.clear();
  if(active && theRobotInfo.number != 1)
  {
    fieldPlayers.push_back(theRobotInfo.number);
    if(theRobotInfo.number != theDefenderRole.defenderNumber)
      candidates.push_back({theRobotInfo.number, ballDistance(theRobotPose.translation, theRobotPose * theBallModel.estimate.position, theBallModel.timeWhenLastSeen),
        previousRole == PlayerRole::ballPlayer});
  }
  for(const Teammate& teammate : theTeamData.teammates)
  {
    if(teammate.isPenalized || teammate.number == 1 || teammate.number == theRobotInfo.number)
      continue;
    fieldPlayers.push_back(teammate.number);
    if(teammate.number != theDefenderRole.defenderNumber)
      candidates.push_back({teammate.number, ballDistance(teammate.theRobotPose.translation, teammate.theRobotPose * teammate.theBallModel.estimate.position, teammate.theBallModel.timeWhenLastSeen),
        teammate.theTeamBehaviorStatus.role.role == PlayerRole::ballPlayer});
  }
  const int ballPlayer = chooseBallPlayer(candidates);

  // Everyone else supports, in ascending player number.
  std::sort(fieldPlayers.begin(), fieldPlayers.end());
  int supporters = 0;
  for(int number : fieldPlayers)
    if(number != ballPlayer)
    {
      if(number == theRobotInfo.number)
        teamBehaviorStatus.role.role = static_cast<PlayerRole::RoleType>(std::min(PlayerRole::firstSupporterRole + supporters, PlayerRole::numOfRoleTypes - 1));
      ++supporters;
    }
  teamBehaviorStatus.role.numOfActiveSupporters = supporters;
  if(!active)
    teamBehaviorStatus.role.role = PlayerRole::none;
  else if(theRobotInfo.number == 1)
    teamBehaviorStatus.role.role = PlayerRole::goalkeeper;
  else if(theRobotInfo.number == ballPlayer)
    teamBehaviorStatus.role.role = PlayerRole::ballPlayer;
}

float BaselineTeamBehaviorControl::ballDistance(const Vector2f& robotPosition, const Vector2f& ballOnField, unsigned timeWhenLastSeen) const
{
  if(timeWhenLastSeen > 0 && theFrameInfo.getTimeSince(timeWhenLastSeen) <= ballSeenTimeout)
    return (ballOnField - robotPosition).norm();
  if(theTeamBallModel.isValid)
    return (theTeamBallModel.position - robotPosition).norm();
  return unknownBallDistance;
}

int BaselineTeamBehaviorControl::chooseBallPlayer(const std::vector<Candidate>& candidates) const
{
  int best = -1;
  float bestDistance = 0.f;
  for(const Candidate& candidate : candidates)
  {
    const float distance = candidate.ballDistance - (candidate.isBallPlayer ? hysteresis : 0.f);
    if(best == -1 || distance < bestDistance || (distance == bestDistance && candidate.number < best))
    {
      best = candidate.number;
      bestDistance = distance;
    }
  }
  return best;
}
