/**
 * @file PlayDead.cpp
 *
 * This file implements the skill that switches the joints off.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Representations/MotionControl/MotionRequest.h"

SKILL_IMPLEMENTATION(PlayDeadImpl,
{,
  IMPLEMENTS(PlayDead),
  REQUIRES(MotionInfo),
  MODIFIES(MotionRequest),
});

class PlayDeadImpl : public PlayDeadImplBase
{
  void execute(const PlayDead&) override
  {
    theMotionRequest.motion = MotionRequest::playDead;
  }

  /** Done once the motion executes a play-dead phase. */
  bool isDone(const PlayDead&) const override
  {
    return theMotionInfo.executedPhase == MotionPhase::playDead;
  }
};

MAKE_SKILL_IMPLEMENTATION(PlayDeadImpl);
