/**
 * @file InitialCard.cpp
 *
 * This file implements the card for the initial state: stand high and look straight ahead.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Communication/GameInfo.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"

CARD(InitialCard,
{,
  CALLS(Activity),
  CALLS(LookAtAngles),
  CALLS(Stand),
  REQUIRES(GameInfo),
});

class InitialCard : public InitialCardBase
{
  bool preconditions() const override
  {
    return theGameInfo.state == STATE_INITIAL;
  }

  bool postconditions() const override
  {
    return theGameInfo.state != STATE_INITIAL;
  }

  void execute() override
  {
    theActivitySkill(BehaviorStatus::initial);
    theLookAtAnglesSkill(0.f, 0.f, 150_deg);
    theStandSkill(/* high: */ true);
  }
};

MAKE_CARD(InitialCard);
