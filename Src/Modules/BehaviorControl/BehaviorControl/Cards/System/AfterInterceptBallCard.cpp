/**
 * @file AfterInterceptBallCard.cpp
 *
 * This file implements the card that finishes a ball interception that ended in a dive: it is
 * dealt while a diving keyframe motion is requested and played until the robot is up again.
 * (B-Human's card also waits until the robot has stopped falling; this host has no fall-down
 * state, so it waits until the motion executes no fall phase.)
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"

CARD(AfterInterceptBallCard,
{,
  CALLS(Activity),
  CALLS(AfterInterceptBall),
  REQUIRES(GameInfo),
  REQUIRES(MotionInfo),
  USES(MotionRequest),
});

class AfterInterceptBallCard : public AfterInterceptBallCardBase
{
  bool preconditions() const override
  {
    if(theMotionRequest.motion != MotionRequest::keyframeMotion)
      return false;
    const KeyframeMotionRequest::KeyframeMotionID motion = theMotionRequest.keyframeMotionRequest.keyframeMotion;
    return motion == KeyframeMotionRequest::genuflectFromSitting || motion == KeyframeMotionRequest::genuflectStand ||
      motion == KeyframeMotionRequest::genuflectStandDefender || motion == KeyframeMotionRequest::keeperJumpLeft;
  }

  bool postconditions() const override
  {
    return theMotionInfo.executedPhase != MotionPhase::fall && theAfterInterceptBallSkill.isDone();
  }

  void execute() override
  {
    theActivitySkill(BehaviorStatus::afterInterceptBall);
    theAfterInterceptBallSkill(/* allowGetUp: */ theGameInfo.gamePhase != GAME_PHASE_PENALTYSHOOT || theGameInfo.state != STATE_PLAYING);
  }
};

MAKE_CARD(AfterInterceptBallCard);
