/**
 * @file KeyFrameArms.cpp
 *
 * This file implements the skills that request arm keyframe motions for one or both arms.
 * There is no ArmMotionInfo in this host, so the skills never report that they are done.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/MotionControl/ArmMotionRequest.h"

SKILL_IMPLEMENTATION(KeyFrameArmsImpl,
{,
  IMPLEMENTS(KeyFrameArms),
  IMPLEMENTS(KeyFrameSingleArm),
  MODIFIES(ArmMotionRequest),
});

class KeyFrameArmsImpl : public KeyFrameArmsImplBase
{
  void execute(const KeyFrameArms& p) override
  {
    setRequest(p.motion, Arms::left, p.fast);
    setRequest(p.motion, Arms::right, p.fast);
  }

  void execute(const KeyFrameSingleArm& p) override
  {
    setRequest(p.motion, p.arm, p.fast);
  }

  void setRequest(ArmKeyFrameRequest::ArmKeyFrameId motion, Arms::Arm arm, bool fast)
  {
    theArmMotionRequest.armMotion[arm] = ArmMotionRequest::keyFrame;
    theArmMotionRequest.armKeyFrameRequest.arms[arm].motion = motion;
    theArmMotionRequest.armKeyFrameRequest.arms[arm].fast = fast;
  }
};

MAKE_SKILL_IMPLEMENTATION(KeyFrameArmsImpl);
