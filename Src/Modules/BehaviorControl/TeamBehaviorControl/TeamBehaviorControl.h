/**
 * @file Modules/BehaviorControl/TeamBehaviorControl/TeamBehaviorControl.h
 *
 * The team behaviour of the B-Human 2021 code release: no team activity and no role
 * (NoTeamCard), so that every robot decides by itself. Roles for the baseline teams are
 * decided by their cards from player numbers.
 */

#pragma once

#include "Representations/BehaviorControl/TeamBehaviorStatus.h"
#include "Tools/Module/Module.h"

MODULE(TeamBehaviorControl,
{,
  PROVIDES(TeamBehaviorStatus),
});

class TeamBehaviorControl : public TeamBehaviorControlBase
{
  void update(TeamBehaviorStatus& teamBehaviorStatus) override;
};
