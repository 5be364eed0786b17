/**
 * @file Modules/BehaviorControl/CompatDefenderTargetProvider/CompatDefenderTargetProvider.cpp
 *
 * Implementation of the fixture module.
 */

#include "CompatDefenderTargetProvider.h"

MAKE_MODULE(CompatDefenderTargetProvider, behaviorControl);

void CompatDefenderTargetProvider::update(CompatDefenderTarget& compatDefenderTarget)
{
  const Vector2f goal(theFieldDimensions.xPosOwnGroundLine, 0.f);
  const Vector2f ball = theFieldBall.positionOnField;
  const Vector2f toBall = ball - goal;
  const float distance = std::min(maxDistanceToGoal, toBall.norm() * ballDistanceRatio);
  compatDefenderTarget.position = toBall.norm() > 0.f ? Vector2f(goal + toBall.normalized() * distance) : goal;
  compatDefenderTarget.ballZone = ball.x() < 0.f ? CompatDefenderTarget::ownHalf : CompatDefenderTarget::opponentHalf;
}
