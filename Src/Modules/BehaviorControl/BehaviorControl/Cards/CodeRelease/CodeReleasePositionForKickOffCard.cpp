/**
 * @file CodeReleasePositionForKickOffCard.cpp
 *
 * This file implements the ready-state placeholder of B-Human's code release: the robot stands,
 * looks ahead and asks for a real behaviour.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"

CARD(CodeReleasePositionForKickOffCard,
{,
  CALLS(Activity),
  CALLS(LookForward),
  CALLS(Say),
  CALLS(Stand),
});

class CodeReleasePositionForKickOffCard : public CodeReleasePositionForKickOffCardBase
{
  bool preconditions() const override
  {
    return true;
  }

  bool postconditions() const override
  {
    return true;
  }

  void execute() override
  {
    theActivitySkill(BehaviorStatus::codeReleasePositionForKickOff);
    theLookForwardSkill();
    theStandSkill();
    theSaySkill("Please implement a behavior for me!");
  }
};

MAKE_CARD(CodeReleasePositionForKickOffCard);
