/**
 * @file FieldBall.cpp
 *
 * This file implements the methods of the FieldBall representation.
 */

#include "FieldBall.h"
#include "Platform/BHAssert.h"

bool FieldBall::ballWasSeen(int timeInterval) const
{
  return timeSinceBallWasSeen <= timeInterval;
}

namespace
{
  /** Whether the team ball is used instead of the own estimate (see recentBallPositionOnField). */
  bool useTeamBall(const FieldBall& ball, const int ballSeenTimeout, const int ballDisappearedTimeout)
  {
    ASSERT(ballSeenTimeout >= 0);
    const bool ownBallOutdated = ball.timeSinceBallWasSeen > ballSeenTimeout || ball.timeSinceBallDisappeared > ballDisappearedTimeout;
    return ownBallOutdated && ball.timeSinceTeamBallWasValid < ball.timeSinceBallWasSeen;
  }
}

Vector2f FieldBall::recentBallPositionOnField(const int ballSeenTimeout, const int ballDisappearedTimeout) const
{
  return useTeamBall(*this, ballSeenTimeout, ballDisappearedTimeout) ? teamPositionOnField : positionOnField;
}

Vector2f FieldBall::recentBallPositionRelative(const int ballSeenTimeout, const int ballDisappearedTimeout) const
{
  return useTeamBall(*this, ballSeenTimeout, ballDisappearedTimeout) ? teamPositionRelative : positionRelative;
}

Vector2f FieldBall::recentBallEndPositionOnField(const int ballSeenTimeout, const int ballDisappearedTimeout) const
{
  return useTeamBall(*this, ballSeenTimeout, ballDisappearedTimeout) ? teamEndPositionOnField : endPositionOnField;
}

Vector2f FieldBall::recentBallEndPositionRelative(const int ballSeenTimeout, const int ballDisappearedTimeout) const
{
  return useTeamBall(*this, ballSeenTimeout, ballDisappearedTimeout) ? teamEndPositionRelative : endPositionRelative;
}

void FieldBall::recentBallPositions(Vector2f& ballPositionOnField, Vector2f& ballPositionRelative, const int ballSeenTimeout, const int ballDisappearedTimeout) const
{
  const bool team = useTeamBall(*this, ballSeenTimeout, ballDisappearedTimeout);
  ballPositionOnField = team ? teamPositionOnField : positionOnField;
  ballPositionRelative = team ? teamPositionRelative : positionRelative;
}

void FieldBall::recentBallEndPositions(Vector2f& ballEndPositionOnField, Vector2f& ballEndPositionRelative, const int ballSeenTimeout, const int ballDisappearedTimeout) const
{
  const bool team = useTeamBall(*this, ballSeenTimeout, ballDisappearedTimeout);
  ballEndPositionOnField = team ? teamEndPositionOnField : endPositionOnField;
  ballEndPositionRelative = team ? teamEndPositionRelative : endPositionRelative;
}
