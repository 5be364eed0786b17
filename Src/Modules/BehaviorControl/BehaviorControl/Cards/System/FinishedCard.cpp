/**
 * @file FinishedCard.cpp
 *
 * This file implements the card for the finished state: stand and look straight ahead (standing
 * high after a penalty shoot-out).
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Communication/GameInfo.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"

CARD(FinishedCard,
{,
  CALLS(Activity),
  CALLS(LookForward),
  CALLS(Stand),
  REQUIRES(GameInfo),
});

class FinishedCard : public FinishedCardBase
{
  bool preconditions() const override
  {
    return theGameInfo.state == STATE_FINISHED;
  }

  bool postconditions() const override
  {
    return theGameInfo.state != STATE_FINISHED;
  }

  void execute() override
  {
    theActivitySkill(BehaviorStatus::finished);
    theLookForwardSkill();
    theStandSkill(/* high: */ theGameInfo.gamePhase == GAME_PHASE_PENALTYSHOOT);
  }
};

MAKE_CARD(FinishedCard);
