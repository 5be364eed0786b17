/**
 * @file BaselineSupporterCard.cpp
 *
 * This file implements the supporters of the baseline teams, the catch-all card of the deck. A
 * supporter stands at an offset from the ball given by its supporter index (its lane), with the
 * y of the ball scaled by ballYFactor, clipped to an x range and to the field, at least
 * minBallDistance away from the ball, facing and looking at it. Without a known ball it takes its
 * position relative to the centre spot.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/BehaviorControl/Skills.h"
#include "Representations/BehaviorControl/TeamBehaviorStatus.h"
#include "Representations/Communication/RobotInfo.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Modeling/RobotPose.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/Math/BHMath.h"
#include "Tools/Module/ParameterRulesRegistry.h"
#include <algorithm>
#include <vector>

CARD(BaselineSupporterCard,
{,
  CALLS(Activity),
  CALLS(LookActive),
  CALLS(LookAtBall),
  CALLS(WalkToPoint),
  REQUIRES(FieldBall),
  REQUIRES(FieldDimensions),
  REQUIRES(RobotInfo),
  REQUIRES(RobotPose),
  REQUIRES(TeamBehaviorStatus),
  LOADS_PARAMETERS(
  {,
    (std::vector<Vector2f>) offsets, /**< The offset from the ball for each supporter index (mm; the last one for higher indices). */
    (float) ballYFactor, /**< The ball's y counts this much for the supporter's y. */
    (Rangef) xRange, /**< The range of the supporter's x (mm). */
    (float) sidelineMargin, /**< Supporters stay this far inside the sidelines (mm). */
    (float) minBallDistance, /**< Supporters stay at least this far from the ball (mm). */
    (int) ballSeenTimeout, /**< The ball is known if seen (or the team ball valid) this recently (ms). */
    (float) walkSpeed, /**< The walk speed (fraction of the maximum). */
  }),
});

class BaselineSupporterCard : public BaselineSupporterCardBase
{
  bool preconditions() const override
  {
    return true;
  }

  bool postconditions() const override
  {
    return true;
  }

  void execute() override
  {
    theActivitySkill(BehaviorStatus::supporter);
    const bool ballKnown = theFieldBall.ballWasSeen(ballSeenTimeout) || theFieldBall.timeSinceTeamBallWasValid <= ballSeenTimeout;
    const Vector2f ball = ballKnown ? theFieldBall.recentBallPositionOnField(ballSeenTimeout) : Vector2f::Zero();
    const Vector2f position = supportPosition(ball);
    theWalkToPointSkill(theRobotPose.inversePose * Pose2f((ball - position).angle(), position), walkSpeed);
    if(ballKnown)
      theLookAtBallSkill();
    else
      theLookActiveSkill();
  }

  /** The lane index: the supporter index, or without a supporter role one by player number. */
  std::size_t lane() const
  {
    const int index = theTeamBehaviorStatus.role.supporterIndex();
    const int lane = index >= 0 ? index : std::max(theRobotInfo.number - 2, 0);
    return std::min(static_cast<std::size_t>(lane), offsets.size() - 1);
  }

  /** The supporting position for a ball position (field coordinates). */
  Vector2f supportPosition(const Vector2f& ball) const
  {
    const Vector2f offset = offsets.empty() ? Vector2f(-1000.f, 0.f) : offsets[lane()];
    Vector2f position(xRange.limit(ball.x() + offset.x()), ballYFactor * ball.y() + offset.y());
    const Vector2f fromBall = position - ball;
    if(fromBall.norm() < minBallDistance)
      position = ball + (fromBall.norm() > 1.f ? Vector2f(fromBall.normalized(minBallDistance)) : Vector2f(-minBallDistance, 0.f));
    const float maxX = theFieldDimensions.xPosOpponentGroundLine - sidelineMargin;
    const float maxY = theFieldDimensions.yPosLeftSideline - sidelineMargin;
    return Vector2f(clip(position.x(), -maxX, maxX), clip(position.y(), -maxY, maxY));
  }
};

MAKE_CARD(BaselineSupporterCard);

MAKE_PARAMETER_RULES(BaselineSupporterCard, BaselineSupporterCardCard::Parameters, parameters, rules)
{
  rules.within("ballYFactor", parameters.ballYFactor, 0, 1);
  rules.atLeast("xRange.max", parameters.xRange.max, parameters.xRange.min);
  rules.nonNegative("sidelineMargin", parameters.sidelineMargin);
  rules.nonNegative("minBallDistance", parameters.minBallDistance);
  rules.nonNegative("ballSeenTimeout", parameters.ballSeenTimeout);
  rules.within("walkSpeed", parameters.walkSpeed, 0, 1);
}
