/**
 * @file Modules/BehaviorControl/TeamBehaviorControl/TeamBehaviorControl.cpp
 *
 * Implementation of the code release's team behaviour.
 */

#include "TeamBehaviorControl.h"

MAKE_MODULE(TeamBehaviorControl, behaviorControl);

void TeamBehaviorControl::update(TeamBehaviorStatus& teamBehaviorStatus)
{
  teamBehaviorStatus.teamActivity = TeamBehaviorStatus::noTeam;
  teamBehaviorStatus.role = PlayerRole();
}
