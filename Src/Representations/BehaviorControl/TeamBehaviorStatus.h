/**
 * @file TeamBehaviorStatus.h
 *
 * This file declares a representation of the team behavior's state that the robot shares with
 * its teammates.
 */

#pragma once

#include "Representations/BehaviorControl/PlayerRole.h"
#include "Representations/BehaviorControl/TeammateRoles.h"
#include "Representations/BehaviorControl/TimeToReachBall.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/Enum.h"

STREAMABLE(TeamBehaviorStatus,
{
  ENUM(TeamActivity,
  {,
    noTeam,
  });
  static constexpr TeamActivity numOfTeamActivities = numOfTeamActivitys,

  (TeamActivity)(noTeam) teamActivity, /**< What the team is doing. */
  (TimeToReachBall) timeToReachBall, /**< When the robot will reach the ball. */
  (TeammateRoles) teammateRoles, /**< The role assignment of the team. */
  (PlayerRole) role, /**< The robot's role. */
});
