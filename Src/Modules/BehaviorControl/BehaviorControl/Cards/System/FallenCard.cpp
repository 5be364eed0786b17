/**
 * @file FallenCard.cpp
 *
 * This file implements the card that gets a fallen robot up. This host has no fall-down state;
 * a robot counts as fallen while the motion executes a fall or get-up phase, and the card is
 * left once the motion executes anything else.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"

CARD(FallenCard,
{,
  CALLS(Activity),
  CALLS(Annotation),
  CALLS(GetUpEngine),
  CALLS(LookForward),
  REQUIRES(MotionInfo),
});

class FallenCard : public FallenCardBase
{
  bool preconditions() const override
  {
    return theMotionInfo.executedPhase == MotionPhase::fall || theMotionInfo.executedPhase == MotionPhase::getUp;
  }

  bool postconditions() const override
  {
    return !preconditions();
  }

  void execute() override
  {
    theAnnotationSkill("Getting up.");
    theActivitySkill(BehaviorStatus::fallen);
    theLookForwardSkill();
    theGetUpEngineSkill();
  }
};

MAKE_CARD(FallenCard);
