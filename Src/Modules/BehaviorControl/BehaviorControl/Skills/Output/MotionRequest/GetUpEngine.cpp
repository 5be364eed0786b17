/**
 * @file GetUpEngine.cpp
 *
 * This file implements the skill that makes the robot get up.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Representations/MotionControl/MotionRequest.h"

SKILL_IMPLEMENTATION(GetUpEngineImpl,
{,
  IMPLEMENTS(GetUpEngine),
  REQUIRES(MotionInfo),
  MODIFIES(MotionRequest),
});

class GetUpEngineImpl : public GetUpEngineImplBase
{
  void execute(const GetUpEngine&) override
  {
    theMotionRequest.motion = MotionRequest::getUp;
  }

  /** Done once the motion executes a get-up phase. */
  bool isDone(const GetUpEngine&) const override
  {
    return theMotionInfo.executedPhase == MotionPhase::getUp;
  }
};

MAKE_SKILL_IMPLEMENTATION(GetUpEngineImpl);
