/**
 * @file Modules/BehaviorControl/FieldBallProvider/FieldBallProvider.h
 *
 * Computes FieldBall, the ball as the behaviour sees it: own estimate and team ball in field and
 * robot coordinates, where they will stop, whether the ball rolls towards a goal, and when it
 * crosses the robot's y axis.
 */

#pragma once

#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/Configuration/BallSpecification.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/TeamBallModel.h"
#include "Tools/Module/Module.h"

MODULE(FieldBallProvider,
{,
  REQUIRES(BallModel),
  REQUIRES(BallSpecification),
  REQUIRES(FieldDimensions),
  REQUIRES(FrameInfo),
  REQUIRES(RobotPose),
  REQUIRES(TeamBallModel),
  PROVIDES(FieldBall),
  DEFINES_PARAMETERS(
  {,
    (float)(100.f) minRollingSpeed, /**< Slower balls are not considered rolling (mm/s). */
  }),
});

class FieldBallProvider : public FieldBallProviderBase
{
  void update(FieldBall& fieldBall) override;

  /** Where a ball at position with velocity (same frame) stops under the ball's friction. */
  Vector2f endPosition(const Vector2f& position, const Vector2f& velocity) const;

  /** Whether a ball rolling from position with velocity (field frame) crosses the goal line at x between the posts. */
  bool rollsIntoGoal(const Vector2f& position, const Vector2f& velocity, float goalLineX) const;
};
