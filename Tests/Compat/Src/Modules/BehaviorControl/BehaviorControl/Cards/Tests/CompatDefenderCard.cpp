/**
 * @file CompatDefenderCard.cpp
 *
 * Compatibility fixture: an option-style card written only against the B-Human 2021 API
 * (CARD with CALLS, REQUIRES and DEFINES_PARAMETERS; CabslCard.h states). It walks to the
 * target of CompatDefenderTarget and waits there, looking at the ball.
 */

#include "Representations/BehaviorControl/CompatDefenderTarget.h"
#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Modeling/RobotPose.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/BehaviorControl/Framework/Card/CabslCard.h"

CARD(CompatDefenderCard,
{,
  CALLS(Activity),
  CALLS(LookAtBall),
  CALLS(Stand),
  CALLS(WalkToPoint),
  REQUIRES(CompatDefenderTarget),
  REQUIRES(FieldBall),
  REQUIRES(RobotPose),
  DEFINES_PARAMETERS(
  {,
    (float)(150.f) arrivedDistance, /**< Closer than this to the target counts as there (mm). */
    (float)(400.f) leaveDistance, /**< Farther than this from the target starts walking again (mm). */
    (int)(500) minWalkTime, /**< Walk at least this long before waiting (ms). */
  }),
});

class CompatDefenderCard : public CompatDefenderCardBase
{
  bool preconditions() const override
  {
    return true;
  }

  bool postconditions() const override
  {
    return true;
  }

  option
  {
    theActivitySkill(BehaviorStatus::unknown);
    theLookAtBallSkill();
    const float distance = (theCompatDefenderTarget.position - theRobotPose.translation).norm();

    initial_state(walkToTarget)
    {
      transition
      {
        if(distance < arrivedDistance && state_time >= minWalkTime)
          goto waitAtTarget;
      }
      action
      {
        const Vector2f target = theRobotPose.inversePose * theCompatDefenderTarget.position;
        theWalkToPointSkill(Pose2f(target.angle(), target));
      }
    }

    state(waitAtTarget)
    {
      transition
      {
        if(distance > leaveDistance)
          goto walkToTarget;
      }
      action
      {
        theStandSkill();
      }
    }
  }
};

MAKE_CARD(CompatDefenderCard);
