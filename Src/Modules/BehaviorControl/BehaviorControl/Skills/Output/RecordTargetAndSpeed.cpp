/**
 * @file RecordTargetAndSpeed.cpp
 *
 * This file implements the skill that stores the walk target and speed in the BehaviorStatus.
 * The maximum forward speed of the walk is a parameter here (B-Human reads it from the walking
 * engine's output); its default is the 2021 walking engine's maximum.
 *
 * @author mcsda
 */

#include "Platform/BHAssert.h"
#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/BehaviorControl/Skills.h"

SKILL_IMPLEMENTATION(RecordTargetAndSpeedImpl,
{,
  IMPLEMENTS(RecordTargetAndSpeed),
  MODIFIES(BehaviorStatus),
  DEFINES_PARAMETERS(
  {,
    (float)(250.f) maxForwardSpeed, /**< The maximum forward speed of the walk (mm/s). */
  }),
});

class RecordTargetAndSpeedImpl : public RecordTargetAndSpeedImplBase
{
  void execute(const RecordTargetAndSpeed& p) override
  {
    ASSERT(p.speed >= 0.f && p.speed <= 1.f);
    theBehaviorStatus.walkingTo = p.target;
    theBehaviorStatus.speed = p.speed * maxForwardSpeed;
  }
};

MAKE_SKILL_IMPLEMENTATION(RecordTargetAndSpeedImpl);
