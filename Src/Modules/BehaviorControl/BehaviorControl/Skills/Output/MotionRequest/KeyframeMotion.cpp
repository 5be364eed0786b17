/**
 * @file KeyframeMotion.cpp
 *
 * This file implements the skill that executes a keyframe motion.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Representations/MotionControl/MotionRequest.h"

SKILL_IMPLEMENTATION(KeyframeMotionImpl,
{,
  IMPLEMENTS(KeyframeMotion),
  REQUIRES(MotionInfo),
  MODIFIES(MotionRequest),
});

class KeyframeMotionImpl : public KeyframeMotionImplBase
{
  void execute(const KeyframeMotion& p) override
  {
    theMotionRequest.motion = MotionRequest::keyframeMotion;
    theMotionRequest.keyframeMotionRequest.keyframeMotion = p.id;
    theMotionRequest.keyframeMotionRequest.mirror = p.mirror;
  }

  /** Done once the motion executes this keyframe motion (with this mirroring). */
  bool isDone(const KeyframeMotion& p) const override
  {
    return theMotionInfo.isKeyframeMotion(p.id, p.mirror);
  }
};

MAKE_SKILL_IMPLEMENTATION(KeyframeMotionImpl);
