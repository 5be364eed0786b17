/**
 * @file BaselineGoalkeeperCard.cpp
 *
 * This file implements the goalkeeper of the baseline teams. It stands on a line a bit in front
 * of the own goal line, at the ball's y clipped to the goal width, facing and looking at the ball.
 * When the ball is in the own penalty area and close to it, it goes to the ball and kicks it
 * towards the opponent half (not during an opponent set play); it returns to the goal when the
 * ball has left the area or got farther away (with hysteresis), or after the kick.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/BehaviorControl/Skills.h"
#include "Representations/BehaviorControl/TeamBehaviorStatus.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/Communication/TeamInfo.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Modeling/RobotPose.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/BehaviorControl/Framework/Card/CabslCard.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Math/BHMath.h"
#include "Tools/Module/ParameterRulesRegistry.h"

CARD(BaselineGoalkeeperCard,
{,
  CALLS(Activity),
  CALLS(GoToBallAndKick),
  CALLS(LookActive),
  CALLS(LookAtBall),
  CALLS(WalkToPoint),
  REQUIRES(FieldBall),
  REQUIRES(FieldDimensions),
  REQUIRES(GameInfo),
  REQUIRES(OwnTeamInfo),
  REQUIRES(RobotPose),
  REQUIRES(TeamBehaviorStatus),
  LOADS_PARAMETERS(
  {,
    (float) goalLineOffset, /**< How far in front of the own goal line the keeper stands (mm). */
    (float) goalPostMargin, /**< The keeper's y stays this far inside the goal posts (mm). */
    (float) clearDistance, /**< A ball in the own penalty area closer than this is cleared (mm). */
    (float) clearHysteresis, /**< Clearing stops when the ball is this much farther away or this far outside the area (mm). */
    (KickInfo::KickType) clearKickType, /**< The kick that clears the ball. */
    (float) clearKickLength, /**< How far the clearing kick should go (mm). */
    (int) ballSeenTimeout, /**< The ball is known if seen (or the team ball valid) this recently (ms). */
    (float) walkSpeed, /**< The walk speed while guarding the goal (fraction of the maximum). */
  }),
});

class BaselineGoalkeeperCard : public BaselineGoalkeeperCardBase
{
  bool preconditions() const override
  {
    return theTeamBehaviorStatus.role.isGoalkeeper();
  }

  bool postconditions() const override
  {
    return !preconditions();
  }

  option
  {
    theActivitySkill(BehaviorStatus::goalkeeper);

    initial_state(guardGoal)
    {
      transition
      {
        if(shouldClear(clearDistance, 0.f))
          goto clearBall;
      }

      action
      {
        theWalkToPointSkill(theRobotPose.inversePose * guardPose(), walkSpeed);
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
        if(theGoToBallAndKickSkill.isDone() || !shouldClear(clearDistance + clearHysteresis, clearHysteresis))
          goto guardGoal;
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
   * Whether to clear the ball: the own ball is seen, is at most areaMargin outside the own penalty
   * area and closer than distance, and the opponent team has no set play.
   */
  bool shouldClear(float distance, float areaMargin) const
  {
    const bool opponentSetPlay = theGameInfo.setPlay != SET_PLAY_NONE && theGameInfo.kickingTeam != theOwnTeamInfo.teamNumber;
    return !opponentSetPlay && theFieldBall.ballWasSeen(ballSeenTimeout) && theFieldBall.distanceToOwnPenaltyArea <= areaMargin &&
      theFieldBall.distanceToOwnPenaltyArea >= 0.f && theFieldBall.positionRelative.norm() < distance;
  }

  /** The pose on the guard line at the ball's y (clipped to the goal), facing the ball (field coordinates). */
  Pose2f guardPose() const
  {
    const Vector2f ball = ballKnown() ? theFieldBall.recentBallPositionOnField(ballSeenTimeout) : Vector2f::Zero();
    const Vector2f position(theFieldDimensions.xPosOwnGroundLine + goalLineOffset,
      clip(ball.y(), theFieldDimensions.yPosRightGoal + goalPostMargin, theFieldDimensions.yPosLeftGoal - goalPostMargin));
    return Pose2f((ball - position).angle(), position);
  }
};

MAKE_CARD(BaselineGoalkeeperCard);

MAKE_PARAMETER_RULES(BaselineGoalkeeperCard, BaselineGoalkeeperCardCard::Parameters, parameters, rules)
{
  rules.nonNegative("goalLineOffset", parameters.goalLineOffset);
  rules.nonNegative("goalPostMargin", parameters.goalPostMargin);
  rules.nonNegative("clearDistance", parameters.clearDistance);
  rules.nonNegative("clearHysteresis", parameters.clearHysteresis);
  rules.positive("clearKickLength", parameters.clearKickLength);
  rules.nonNegative("ballSeenTimeout", parameters.ballSeenTimeout);
  rules.within("walkSpeed", parameters.walkSpeed, 0, 1);
}
