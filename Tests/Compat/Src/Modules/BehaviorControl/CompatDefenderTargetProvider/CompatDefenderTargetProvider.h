/**
 * @file Modules/BehaviorControl/CompatDefenderTargetProvider/CompatDefenderTargetProvider.h
 *
 * Compatibility fixture: a module written only against the B-Human 2021 API. It places the
 * defender on the line from the ball to the own goal centre, closer to the goal when the ball
 * is closer.
 */

#pragma once

#include "Representations/BehaviorControl/CompatDefenderTarget.h"
#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Tools/Module/Module.h"

MODULE(CompatDefenderTargetProvider,
{,
  REQUIRES(FieldBall),
  REQUIRES(FieldDimensions),
  PROVIDES(CompatDefenderTarget),
  DEFINES_PARAMETERS(
  {,
    (float)(2000.f) maxDistanceToGoal, /**< The defender never stands farther from the goal centre (mm). */
    (float)(0.5f) ballDistanceRatio, /**< Fraction of the ball's distance to the goal (0..1). */
  }),
});

class CompatDefenderTargetProvider : public CompatDefenderTargetProviderBase
{
  void update(CompatDefenderTarget& compatDefenderTarget) override;
};
