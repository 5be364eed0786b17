/**
 * @file GoToBallAndKick.cpp
 *
 * This file implements the skill that goes to the ball and kicks it. It lets the motion walk to
 * the ball and kick (WalkToBallAndKick) and moves the head with GoToBallHeadControl.
 * B-Human's version plans the way with a path planner (far) or LibWalk's obstacle avoidance
 * (close), lets the goalkeeper ignore obstacles near the ball, takes the kick pose and range from
 * KickInfo and turns after kicks that leave the ball beside the robot. This host has no path
 * planner and no KickInfo provider: the walk goes straight (empty obstacle avoidance), the kick
 * pose is taken to be at the ball (for the walk target and the head), there is no turn after the
 * kick, and only the forward fast kicks can be dosed by length (as in B-Human: 0 below 1 m,
 * 1 above 6 m, linear between); all other kicks use full power.
 * The skill is done in the frame after a kick that ended since the skill started (or since it
 * was done last): MotionInfo's lastKickTimestamp is newer than it was then.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/BehaviorControl/Skills.h"
#include "Representations/MotionControl/MotionInfo.h"
#include <limits>

SKILL_IMPLEMENTATION(GoToBallAndKickImpl,
{,
  IMPLEMENTS(GoToBallAndKick),
  CALLS(GoToBallHeadControl),
  CALLS(RecordTargetAndSpeed),
  CALLS(WalkToBallAndKick),
  REQUIRES(FieldBall),
  REQUIRES(MotionInfo),
});

class GoToBallAndKickImpl : public GoToBallAndKickImplBase
{
  void execute(const GoToBallAndKick& p) override
  {
    if(kicked)
    {
      startKickTimestamp = theMotionInfo.lastKickTimestamp;
      kicked = false;
    }
    else if(theMotionInfo.lastKickTimestamp > startKickTimestamp)
      kicked = true;

    const Pose2f kickPose(p.targetDirection, theFieldBall.endPositionRelative);
    theRecordTargetAndSpeedSkill(kickPose.translation, 1.f);
    theGoToBallHeadControlSkill(kickPose.translation.norm(), /* lookAtKickTarget: */ true,
      /* kickTargetRelative: */ theFieldBall.endPositionRelative + Vector2f(kickLength(p.length), 0.f).rotated(p.targetDirection));
    theWalkToBallAndKickSkill(p.targetDirection, p.kickType, p.alignPrecisely, kickLengthToPower(p.kickType, p.length), p.speed,
      MotionRequest::ObstacleAvoidance(), p.preStepAllowed, p.turnKickAllowed, p.directionPrecision);
  }

  void reset(const GoToBallAndKick&) override
  {
    startKickTimestamp = theMotionInfo.lastKickTimestamp;
    kicked = false;
  }

  /** Done after a kick that ended since the skill started (or was done last). */
  bool isDone(const GoToBallAndKick&) const override
  {
    return kicked || theMotionInfo.lastKickTimestamp > startKickTimestamp;
  }

  /**
   * The kick power for a kick length.
   * @param kickType The kick.
   * @param length The length (mm).
   * @return The power in [0, 1].
   */
  static float kickLengthToPower(KickInfo::KickType kickType, float length)
  {
    if(kickType == KickInfo::forwardFastRight || kickType == KickInfo::forwardFastLeft)
      return length < 1000.f ? 0.f : length > 6000.f ? 1.f
                                                     : (length - 1000.f) / 5000.f;
    return 1.f;
  }

  /** The distance from the ball to the point the head looks at when it looks at the kick target (mm). */
  static float kickLength(float length)
  {
    return length == std::numeric_limits<float>::max() ? 1000.f : length;
  }

  unsigned startKickTimestamp = 0; /**< MotionInfo's kick timestamp when the skill started or was done last. */
  bool kicked = false; /**< Whether the current execution found a new kick (the skill is done). */
};

MAKE_SKILL_IMPLEMENTATION(GoToBallAndKickImpl);
