/**
 * @file SetCard.cpp
 *
 * This file implements the card for the set state: stand high and look at the place where the
 * ball will be put into play (the robot that plays the ball, or the goalkeeper before an
 * opponent penalty kick), look around ignoring the ball (all others), or look straight ahead
 * (penalty shoot-out).
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/BehaviorControl/TeamBehaviorStatus.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/Communication/TeamInfo.h"
#include "Representations/Configuration/BallSpecification.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Modeling/RobotPose.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"

CARD(SetCard,
{,
  CALLS(Activity),
  CALLS(LookActive),
  CALLS(LookAtPoint),
  CALLS(LookForward),
  CALLS(Stand),
  REQUIRES(BallSpecification),
  REQUIRES(FieldDimensions),
  REQUIRES(GameInfo),
  REQUIRES(OwnTeamInfo),
  REQUIRES(RobotPose),
  REQUIRES(TeamBehaviorStatus),
});

class SetCard : public SetCardBase
{
  bool preconditions() const override
  {
    return theGameInfo.state == STATE_SET;
  }

  bool postconditions() const override
  {
    return theGameInfo.state != STATE_SET;
  }

  void execute() override
  {
    theActivitySkill(BehaviorStatus::set);
    const bool penaltyKick = theGameInfo.setPlay == SET_PLAY_PENALTY_KICK;
    const bool ownKick = theGameInfo.kickingTeam == theOwnTeamInfo.teamNumber;
    if(theGameInfo.gamePhase == GAME_PHASE_PENALTYSHOOT)
      theLookForwardSkill();
    else if(penaltyKick && !ownKick ? theTeamBehaviorStatus.role.isGoalkeeper() : theTeamBehaviorStatus.role.playsTheBall())
    {
      const Vector2f ballPlacement = penaltyKick ? Vector2f(ownKick ? theFieldDimensions.xPosOpponentPenaltyMark : theFieldDimensions.xPosOwnPenaltyMark, 0.f) : Vector2f::Zero();
      const Vector2f ballRelative = theRobotPose.inversePose * ballPlacement;
      theLookAtPointSkill(Vector3f(ballRelative.x(), ballRelative.y(), theBallSpecification.radius));
    }
    else
      theLookActiveSkill(/* withBall: */ false, /* ignoreBall: */ true);
    theStandSkill(/* high: */ true);
  }
};

MAKE_CARD(SetCard);
