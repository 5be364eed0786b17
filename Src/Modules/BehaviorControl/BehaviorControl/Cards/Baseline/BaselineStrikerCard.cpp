/**
 * @file BaselineStrikerCard.cpp
 *
 * This file implements the ball player of the baseline teams. With the ball in sight it goes to
 * the ball and kicks: at the opponent goal when the ball is within shootingDistance of it (the
 * kick dosed to reach a bit beyond the goal line), otherwise, if passing is on, to a teammate
 * ahead of the ball, else towards the opponent goal with the advance kick. Without its own ball
 * it walks to the team ball or, if there is none, turns on the spot to find the ball. During an
 * opponent set play it waits freeKickDistance from the ball on the side of the own goal.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/BehaviorControl/Skills.h"
#include "Representations/BehaviorControl/TeamBehaviorStatus.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/Communication/TeamData.h"
#include "Representations/Communication/TeamInfo.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Modeling/RobotPose.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/BehaviorControl/Framework/Card/CabslCard.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Math/BHMath.h"
#include "Tools/Module/ParameterRulesRegistry.h"
#include <algorithm>

CARD(BaselineStrikerCard,
{,
  CALLS(Activity),
  CALLS(GoToBallAndKick),
  CALLS(LookActive),
  CALLS(LookAtBall),
  CALLS(PassTarget),
  CALLS(WalkAtRelativeSpeed),
  CALLS(WalkToPoint),
  REQUIRES(FieldBall),
  REQUIRES(FieldDimensions),
  REQUIRES(GameInfo),
  REQUIRES(OwnTeamInfo),
  REQUIRES(RobotPose),
  REQUIRES(TeamBehaviorStatus),
  REQUIRES(TeamData),
  LOADS_PARAMETERS(
  {,
    (float) shootingDistance, /**< The ball is kicked at the goal when it is closer than this to the goal centre (mm). */
    (float) shootingHysteresis, /**< ... and still when it is up to this much farther (mm). */
    (KickInfo::KickType) shootKickType, /**< The kick at the goal. */
    (float) shootOvershoot, /**< The kick at the goal should roll this far beyond the goal line (mm). */
    (KickInfo::KickType) advanceKickType, /**< The kick towards the goal from farther away. */
    (float) advanceKickLength, /**< How far the advance kick should go (mm). */
    (bool) passing, /**< Whether to pass to a teammate ahead when far from the goal. */
    (KickInfo::KickType) passKickType, /**< The pass kick. */
    (float) passMinAhead, /**< A pass target is at least this far ahead of the ball (x, mm). */
    (Rangef) passDistance, /**< The range of pass lengths (mm). */
    (float) walkSpeed, /**< The walk speed (fraction of the maximum). */
    (float) searchTurnSpeed, /**< The turn speed while searching the ball (fraction of the maximum). */
    (float) freeKickDistance, /**< The distance kept from the ball during an opponent set play (mm). */
    (int) ballSeenTimeout, /**< The own ball is used if seen this recently (ms). */
  }),
});

class BaselineStrikerCard : public BaselineStrikerCardBase
{
  bool preconditions() const override
  {
    return theTeamBehaviorStatus.role.playsTheBall();
  }

  bool postconditions() const override
  {
    return !preconditions();
  }

  option
  {
    theActivitySkill(BehaviorStatus::striker);

    common_transition
    {
      if(theGameInfo.setPlay != SET_PLAY_NONE && theGameInfo.kickingTeam != theOwnTeamInfo.teamNumber)
        goto waitForFreeKick;
      if(!theFieldBall.ballWasSeen(ballSeenTimeout))
      {
        if(theFieldBall.timeSinceTeamBallWasValid <= ballSeenTimeout)
          goto walkToTeamBall;
        goto searchForBall;
      }
    }

    initial_state(advance)
    {
      transition
      {
        if(ballToGoalDistance() < shootingDistance)
          goto kickAtGoal;
        if(choosePassTarget(passMinAhead))
          goto pass;
      }

      action
      {
        thePassTargetSkill(-1);
        kickTowards(goalCentre(), advanceKickType, advanceKickLength);
      }
    }

    state(kickAtGoal)
    {
      transition
      {
        if(ballToGoalDistance() > shootingDistance + shootingHysteresis)
          goto advance;
      }

      action
      {
        thePassTargetSkill(-1);
        kickTowards(goalCentre(), shootKickType, ballToGoalDistance() + shootOvershoot);
      }
    }

    state(pass)
    {
      transition
      {
        if(ballToGoalDistance() < shootingDistance)
          goto kickAtGoal;
        if(theGoToBallAndKickSkill.isDone() || !passTargetStillValid())
          goto advance;
      }

      action
      {
        const Vector2f target = passTarget->theRobotPose.translation;
        thePassTargetSkill(passTarget->number, theRobotPose.inversePose * target);
        kickTowards(target, passKickType, (target - theFieldBall.positionOnField).norm());
      }
    }

    state(walkToTeamBall)
    {
      transition
      {
        goto advance;
      }

      action
      {
        thePassTargetSkill(-1);
        const Vector2f ball = theFieldBall.teamPositionRelative;
        theWalkToPointSkill(Pose2f(ball.angle(), ball), walkSpeed);
        theLookAtBallSkill();
      }
    }

    state(searchForBall)
    {
      transition
      {
        goto advance;
      }

      action
      {
        thePassTargetSkill(-1);
        theWalkAtRelativeSpeedSkill(Pose2f(searchTurnSpeed, 0.f, 0.f));
        theLookActiveSkill();
      }
    }

    state(waitForFreeKick)
    {
      transition
      {
        goto advance;
      }

      action
      {
        thePassTargetSkill(-1);
        const Vector2f ball = theFieldBall.recentBallPositionOnField(ballSeenTimeout);
        const Vector2f fromBall = Vector2f(theFieldDimensions.xPosOwnGroundLine, 0.f) - ball;
        const Vector2f position = ball + (fromBall.norm() > 1.f ? Vector2f(fromBall.normalized(freeKickDistance)) : Vector2f(-freeKickDistance, 0.f));
        theWalkToPointSkill(theRobotPose.inversePose * Pose2f((ball - position).angle(), position), walkSpeed);
        theLookAtBallSkill();
      }
    }
  }

  /** The centre of the opponent goal line (field coordinates). */
  Vector2f goalCentre() const
  {
    return Vector2f(theFieldDimensions.xPosOpponentGroundLine, 0.f);
  }

  /** The distance from the ball to the opponent goal centre (mm). */
  float ballToGoalDistance() const
  {
    return (goalCentre() - theFieldBall.positionOnField).norm();
  }

  /** Goes to the ball and kicks it so that it rolls towards a field position. */
  void kickTowards(const Vector2f& target, KickInfo::KickType kickType, float length)
  {
    const Angle direction = Angle::normalize((target - theFieldBall.positionOnField).angle() - theRobotPose.rotation);
    theGoToBallAndKickSkill(direction, kickType, true, length, true, true, Pose2f(walkSpeed, walkSpeed, walkSpeed));
  }

  /** Whether a teammate is a pass target: active field player, ahead of the ball by minAhead, at a pass distance. */
  bool isPassTarget(const Teammate& teammate, float minAhead) const
  {
    const Vector2f& position = teammate.theRobotPose.translation;
    return !teammate.isPenalized && teammate.number != 1 && position.x() > theFieldBall.positionOnField.x() + minAhead &&
      passDistance.isInside((position - theFieldBall.positionOnField).norm());
  }

  /** Chooses the pass target farthest ahead (nullptr if passing is off or there is none). */
  bool choosePassTarget(float minAhead)
  {
    passTarget = nullptr;
    if(!passing)
      return false;
    for(const Teammate& teammate : theTeamData.teammates)
      if(isPassTarget(teammate, minAhead) && (!passTarget || teammate.theRobotPose.translation.x() > passTarget->theRobotPose.translation.x()))
        passTarget = &teammate;
    return passTarget != nullptr;
  }

  /** Whether the chosen pass target (looked up again by number) still is one, with half the margin ahead. */
  bool passTargetStillValid()
  {
    const int number = passTarget ? passTarget->number : -1;
    passTarget = nullptr;
    for(const Teammate& teammate : theTeamData.teammates)
      if(teammate.number == number && isPassTarget(teammate, 0.5f * passMinAhead))
        passTarget = &teammate;
    return passTarget != nullptr;
  }

  const Teammate* passTarget = nullptr; /**< The teammate passed to (in TeamData, valid in this frame only). */
};

MAKE_CARD(BaselineStrikerCard);

MAKE_PARAMETER_RULES(BaselineStrikerCard, BaselineStrikerCardCard::Parameters, parameters, rules)
{
  rules.nonNegative("shootingDistance", parameters.shootingDistance);
  rules.nonNegative("shootingHysteresis", parameters.shootingHysteresis);
  rules.nonNegative("shootOvershoot", parameters.shootOvershoot);
  rules.positive("advanceKickLength", parameters.advanceKickLength);
  rules.nonNegative("passMinAhead", parameters.passMinAhead);
  rules.nonNegative("passDistance.min", parameters.passDistance.min);
  rules.atLeast("passDistance.max", parameters.passDistance.max, parameters.passDistance.min);
  rules.within("walkSpeed", parameters.walkSpeed, 0, 1);
  rules.within("searchTurnSpeed", parameters.searchTurnSpeed, 0, 1);
  rules.nonNegative("freeKickDistance", parameters.freeKickDistance);
  rules.nonNegative("ballSeenTimeout", parameters.ballSeenTimeout);
}
