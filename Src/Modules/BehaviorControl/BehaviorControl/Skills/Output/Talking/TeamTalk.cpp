/**
 * @file TeamTalk.cpp
 *
 * This file implements the skill that counts down the ball-free time after the opponent's
 * kick-off, spoken by one robot of the team. Simulated robots in this host are silent and have no
 * team talk, so the skill does nothing.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"

SKILL_IMPLEMENTATION(TeamTalkImpl,
{,
  IMPLEMENTS(TeamCountdown),
});

class TeamTalkImpl : public TeamTalkImplBase
{
  void execute(const TeamCountdown&) override {}
};

MAKE_SKILL_IMPLEMENTATION(TeamTalkImpl);
