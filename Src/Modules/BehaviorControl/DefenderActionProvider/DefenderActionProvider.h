/**
 * @file Modules/BehaviorControl/DefenderActionProvider/DefenderActionProvider.h
 *
 * Chooses the MCSDA defender's action: at the start of every decision period it builds the
 * DefenderFeatures (own position from RobotPose, the ball's position and velocity in the field
 * frame from FieldBall and BallModel; the team ball when the own ball was not seen recently)
 * and asks the DefenderPolicy (with the own goal's centre from FieldDimensions, for a policy that
 * uses the goal-line features). Between decisions the action stays.
 *
 * @author mcsda
 */

#pragma once

#include "Representations/BehaviorControl/DefenderAction.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Tools/Module/Module.h"

MODULE(DefenderActionProvider,
{,
  REQUIRES(BallModel),
  REQUIRES(DefenderPolicy),
  REQUIRES(FieldBall),
  REQUIRES(FieldDimensions),
  REQUIRES(FrameInfo),
  REQUIRES(RobotPose),
  PROVIDES(DefenderAction),
  LOADS_PARAMETERS(
  {,
    (int) decisionPeriod, /**< How long an action lasts (ms); the paper's step. */
    (int) ballSeenTimeout, /**< The own ball is used if seen this recently, else the team ball (ms). */
  }),
});

class DefenderActionProvider : public DefenderActionProviderBase
{
  void update(DefenderAction& theDefenderAction) override;

public:
  /** The range of decisionPeriod (ms), stated once for the module and the trainer. */
  static constexpr int minDecisionPeriod = 1;
  static constexpr int maxDecisionPeriod = 60000;

  /** A decisionPeriod or ballSeenTimeout out of range is reported and clipped into it. */
  DefenderActionProvider();

  /** Whether the next decision is due in a frame at time `now` (ms), after the last one in `action`. */
  static bool isDue(const DefenderAction& action, unsigned now, int decisionPeriod);

  /** The own goal's centre, field frame, as the policy's goal-line features take it. */
  static Vector2f ownGoal(const FieldDimensions& fieldDimensions) { return Vector2f(fieldDimensions.xPosOwnGroundLine, 0.f); }

  /** The features of the current situation. */
  static DefenderFeatures features(const RobotPose& robotPose, const FieldBall& fieldBall, const BallModel& ballModel, bool useOwnBall);
};
