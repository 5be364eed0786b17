/**
 * @file MCSDADefenderCard.cpp
 *
 * This file implements the MCSDA defender (Riccio, Capobianco, Nardi, RoboCup 2016): the team's
 * defender (DefenderRole), while the game is playing, executes the action that
 * its learned policy chose for the current decision period (DefenderAction), walking as
 * DefenderMotion says (along the field axes: moveUp towards the opponent goal, moveDown, moveLeft,
 * moveRight, or standing; always turning to face and look at the ball, never walking out of the
 * field), with the parameters `motion` that the trainer's rollouts read from the same file. When
 * it sees the ball within clearDistance (in the own half, if clearOnlyInOwnHalf), it goes to the
 * ball and kicks it towards the opponent goal; it returns to the policy when the ball is farther
 * by clearHysteresis or after the kick. It replaces the defender card in the normalPlay deck.
 * B-Human 2021 assigns no roles, so the defender is chosen by player number (DefenderRole, as
 * RobotInfo::isGoalkeeper() does for the keeper); the activity it reports is a parameter, so that
 * the same file fits trees with and without a defender activity.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/DefenderAction.h"
#include "Representations/BehaviorControl/DefenderRole.h"
#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Modeling/RobotPose.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/BehaviorControl/Framework/Card/CabslCard.h"
#include "Tools/BehaviorControl/ClippedParameter.h"
#include "Tools/BehaviorControl/DefenderMotion.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Debugging/Debugging.h"

CARD(MCSDADefenderCard,
{,
  CALLS(Activity),
  CALLS(GoToBallAndKick),
  CALLS(LookAtBall),
  CALLS(LookForward),
  CALLS(Stand),
  CALLS(WalkAtRelativeSpeed),
  REQUIRES(DefenderAction),
  REQUIRES(DefenderRole),
  REQUIRES(FieldBall),
  REQUIRES(FieldDimensions),
  REQUIRES(GameInfo),
  REQUIRES(RobotPose),
  LOADS_PARAMETERS(
  {,
    (BehaviorStatus::Activity) activity, /**< What the card reports as the robot's activity. */
    (DefenderMotionParameters) motion, /**< How the actions are walked (also the trainer's). */
    (float) clearDistance, /**< A ball seen closer than this is cleared (mm). */
    (float) clearHysteresis, /**< Clearing stops when the ball is this much farther (mm). */
    (bool) clearOnlyInOwnHalf, /**< Whether only balls in the own half are cleared. */
    (KickInfo::KickType) clearKickType, /**< The kick that clears the ball. */
    (int) ballSeenTimeout, /**< The ball counts as seen if seen this recently (ms). */
  }),
});

class MCSDADefenderCard : public MCSDADefenderCardBase
{
public:
  /**
   * Bad motion parameters are reported once; the card then stands instead of walking with them.
   * A negative clearDistance, clearHysteresis or ballSeenTimeout is reported and becomes 0.
   */
  MCSDADefenderCard()
  {
    for(const DefenderMotion::ParameterProblem& problem : DefenderMotion::parameterProblems(motion))
    {
      OUTPUT_ERROR("MCSDADefenderCard: motion." << problem.attribute << " = " << problem.value << " must be " << problem.rule << "; the defender stands");
      motionValid = false;
    }
    ClippedParameter::clip("MCSDADefenderCard", "clearDistance", clearDistance, " mm", decltype(clearDistance)(0));
    ClippedParameter::clip("MCSDADefenderCard", "clearHysteresis", clearHysteresis, " mm", decltype(clearHysteresis)(0));
    ClippedParameter::clip("MCSDADefenderCard", "ballSeenTimeout", ballSeenTimeout, " ms", decltype(ballSeenTimeout)(0));
  }

private:
  bool motionValid = true;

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
    theActivitySkill(activity);

    initial_state(followPolicy)
    {
      transition
      {
        if(shouldClear(clearDistance))
          goto clearBall;
      }

      action
      {
        executeAction(theDefenderAction.chosenAction);
        if(theFieldBall.ballWasSeen(ballSeenTimeout))
          theLookAtBallSkill();
        else
          theLookForwardSkill();
      }
    }

    state(clearBall)
    {
      transition
      {
        if(theGoToBallAndKickSkill.isDone() || !shouldClear(clearDistance + clearHysteresis))
          goto followPolicy;
      }

      action
      {
        const Vector2f target(theFieldDimensions.xPosOpponentGroundLine, 0.f);
        theGoToBallAndKickSkill(Angle::normalize((target - theFieldBall.positionOnField).angle() - theRobotPose.rotation), clearKickType);
      }
    }
  }

  /** Walks along the field axis of an action (or stands), turning towards the ball. */
  void executeAction(DefenderAction::Action move)
  {
    if(!motionValid)
    {
      theStandSkill();
      return;
    }
    const DefenderWalk walk = DefenderMotion::walk(move, theRobotPose, theFieldBall.positionRelative, theFieldDimensions, motion);
    if(walk.stand)
      theStandSkill();
    else
      theWalkAtRelativeSpeedSkill(walk.speed);
  }

  /** Whether the ball is seen closer than distance (and in the own half, if required). */
  bool shouldClear(float distance) const
  {
    return theFieldBall.ballWasSeen(ballSeenTimeout) && theFieldBall.positionRelative.norm() < distance &&
      (!clearOnlyInOwnHalf || theFieldBall.positionOnField.x() < theFieldDimensions.xPosHalfWayLine);
  }
};

MAKE_CARD(MCSDADefenderCard);
