/**
 * @file LookAroundAfterPenaltyCard.cpp
 *
 * This file implements the card that stands and looks left and right right after a penalty has
 * ended, to relocalize: for at least 0.5 s, or up to 3 s while the localization is poor. The head
 * first turns left if the team ball is on the left half of the field (y > 0), as in B-Human.
 * Without a team ball, B-Human chooses at random; this host turns towards the middle of the field
 * first, so that the behaviour stays deterministic.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Infrastructure/ExtendedGameInfo.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/TeamBallModel.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"

CARD(LookAroundAfterPenaltyCard,
{,
  CALLS(Activity),
  CALLS(LookLeftAndRight),
  CALLS(Stand),
  REQUIRES(ExtendedGameInfo),
  REQUIRES(RobotPose),
  REQUIRES(TeamBallModel),
  DEFINES_PARAMETERS(
  {,
    (int)(500) minDuration, /**< The card is played at least this long after the penalty (ms). */
    (int)(3000) maxDuration, /**< The card is played at most this long after the penalty (ms). */
  }),
});

class LookAroundAfterPenaltyCard : public LookAroundAfterPenaltyCardBase
{
  bool preconditions() const override
  {
    return theExtendedGameInfo.timeSinceLastPenaltyEnded == 0;
  }

  bool postconditions() const override
  {
    return theExtendedGameInfo.timeSinceLastPenaltyEnded >= (theRobotPose.quality != RobotPose::poor ? minDuration : maxDuration);
  }

  void execute() override
  {
    theActivitySkill(BehaviorStatus::lookAroundAfterPenalty);
    theLookLeftAndRightSkill(startLeft);
    theStandSkill();
  }

  void reset() override
  {
    if(theTeamBallModel.isValid)
      startLeft = theTeamBallModel.position.y() > 0.f;
    else
      startLeft = (theRobotPose.inversePose * Vector2f::Zero()).y() > 0.f;
  }

  bool startLeft = true; /**< Whether the head turns to the left first. */
};

MAKE_CARD(LookAroundAfterPenaltyCard);
