/**
 * @file BaselineDefenderCard.cpp
 *
 * This file implements the defender of the baseline teams (the team's defender, DefenderRole,
 * while the game is playing), the classic SPL heuristic: it stands on the line
 * from the ball to the own goal centre, at a distance from the goal that is a fraction of the
 * ball's distance to it (clipped to a range), never beyond a line in front of the half-way line,
 * facing and looking at the ball. When it sees the ball in the own half within clearRadius of
 * itself, it goes to the ball and kicks it towards the opponent goal (not during an opponent set
 * play); it returns to its position when the ball is farther by clearHysteresis or after the kick.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/DefenderRole.h"
#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/Communication/TeamInfo.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Modeling/RobotPose.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/BehaviorControl/Framework/Card/CabslCard.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Math/BHMath.h"
#include "Tools/Module/ParameterRulesRegistry.h"

CARD(BaselineDefenderCard,
{,
  CALLS(Activity),
  CALLS(GoToBallAndKick),
  CALLS(LookActive),
  CALLS(LookAtBall),
  CALLS(WalkToPoint),
  REQUIRES(DefenderRole),
  REQUIRES(FieldBall),
  REQUIRES(FieldDimensions),
  REQUIRES(GameInfo),
  REQUIRES(OwnTeamInfo),
  REQUIRES(RobotPose),
  LOADS_PARAMETERS(
  {,
    (float) goalDistanceRatio, /**< The distance from the goal centre as a fraction of the ball's. */
    (Rangef) goalDistance, /**< The range of the distance from the goal centre (mm). */
    (float) halfWayLineMargin, /**< The defender stays this far behind the half-way line (mm). */
    (float) sidelineMargin, /**< The defender stays this far inside the sidelines (mm). */
    (float) clearRadius, /**< A ball in the own half closer than this is cleared (mm). */
    (float) clearHysteresis, /**< Clearing stops when the ball is this much farther away or this far in the opponent half (mm). */
    (KickInfo::KickType) clearKickType, /**< The kick that clears the ball. */
    (float) clearKickLength, /**< How far the clearing kick should go (mm). */
    (int) ballSeenTimeout, /**< The ball is known if seen (or the team ball valid) this recently (ms). */
    (float) walkSpeed, /**< The walk speed while positioning (fraction of the maximum). */
  }),
});

class BaselineDefenderCard : public BaselineDefenderCardBase
{
  bool preconditions() const override
  {
    return theDefenderRole.isDefender && theGameInfo.state == STATE_PLAYING;
  }

  bool postconditions() const override
  {
    return !preconditions();
  }

  option
  {
    theActivitySkill(BehaviorStatus::defender);

    initial_state(position)
    {
      transition
      {
        if(shouldClear(clearRadius, 0.f))
          goto clearBall;
      }

      action
      {
        theWalkToPointSkill(theRobotPose.inversePose * defensePose(), walkSpeed);
        if(ballKnown())
          theLookAtBallSkill();
        else
          theLookActiveSkill();
      }
    }

    state(clearBall)
    {
      transition
      {
        if(theGoToBallAndKickSkill.isDone() || !shouldClear(clearRadius + clearHysteresis, clearHysteresis))
          goto position;
      }

      action
      {
        const Vector2f target(theFieldDimensions.xPosOpponentGroundLine, 0.f);
        theGoToBallAndKickSkill(Angle::normalize((target - theFieldBall.positionOnField).angle() - theRobotPose.rotation), clearKickType, true, clearKickLength);
      }
    }
  }

  /** Whether the ball is known from the own estimate or the team ball. */
  bool ballKnown() const
  {
    return theFieldBall.ballWasSeen(ballSeenTimeout) || theFieldBall.timeSinceTeamBallWasValid <= ballSeenTimeout;
  }

  /**
   * Whether to clear the ball: the own ball is seen, at most halfMargin beyond the half-way line
   * and closer than distance, and the opponent team has no set play.
   */
  bool shouldClear(float distance, float halfMargin) const
  {
    const bool opponentSetPlay = theGameInfo.setPlay != SET_PLAY_NONE && theGameInfo.kickingTeam != theOwnTeamInfo.teamNumber;
    return !opponentSetPlay && theFieldBall.ballWasSeen(ballSeenTimeout) &&
      theFieldBall.positionOnField.x() < theFieldDimensions.xPosHalfWayLine + halfMargin && theFieldBall.positionRelative.norm() < distance;
  }

  /** The defensive pose: on the line from the goal centre to the ball, facing the ball (field coordinates). */
  Pose2f defensePose() const
  {
    const Vector2f goal(theFieldDimensions.xPosOwnGroundLine, 0.f);
    const Vector2f ball = ballKnown() ? theFieldBall.recentBallPositionOnField(ballSeenTimeout) : Vector2f::Zero();
    const Vector2f toBall = ball - goal;
    const float ballDistance = toBall.norm();
    const Vector2f direction = ballDistance > 1.f ? Vector2f(toBall / ballDistance) : Vector2f(1.f, 0.f);
    Vector2f position = goal + direction * goalDistance.limit(goalDistanceRatio * ballDistance);
    // Along the same line back to the line in front of the half-way line.
    const float maxX = theFieldDimensions.xPosHalfWayLine - halfWayLineMargin;
    if(position.x() > maxX && direction.x() > 0.f)
      position = goal + direction * ((maxX - goal.x()) / direction.x());
    position.x() = std::min(position.x(), maxX);
    const float maxY = theFieldDimensions.yPosLeftSideline - sidelineMargin;
    position.y() = clip(position.y(), -maxY, maxY);
    return Pose2f((ball - position).angle(), position);
  }
};

MAKE_CARD(BaselineDefenderCard);

MAKE_PARAMETER_RULES(BaselineDefenderCard, BaselineDefenderCardCard::Parameters, parameters, rules)
{
  rules.within("goalDistanceRatio", parameters.goalDistanceRatio, 0, 1);
  rules.nonNegative("goalDistance.min", parameters.goalDistance.min);
  rules.atLeast("goalDistance.max", parameters.goalDistance.max, parameters.goalDistance.min);
  rules.nonNegative("halfWayLineMargin", parameters.halfWayLineMargin);
  rules.nonNegative("sidelineMargin", parameters.sidelineMargin);
  rules.nonNegative("clearRadius", parameters.clearRadius);
  rules.nonNegative("clearHysteresis", parameters.clearHysteresis);
  rules.positive("clearKickLength", parameters.clearKickLength);
  rules.nonNegative("ballSeenTimeout", parameters.ballSeenTimeout);
  rules.within("walkSpeed", parameters.walkSpeed, 0, 1);
}
