/**
 * @file Modules/BehaviorControl/FieldBallProvider/FieldBallProvider.cpp
 *
 * Implementation of the FieldBall computation.
 */

#include "FieldBallProvider.h"
#include "Tools/Math/PoseTransform.h"
#include <cfloat>

MAKE_MODULE(FieldBallProvider, behaviorControl);

Vector2f FieldBallProvider::endPosition(const Vector2f& position, const Vector2f& velocity) const
{
  const float speed = velocity.norm();
  const float deceleration = -theBallSpecification.friction * 1000.f; // m/s^2 -> mm/s^2
  if(speed <= 0.f || deceleration <= 0.f)
    return position;
  return position + velocity / speed * (speed * speed / (2.f * deceleration));
}

bool FieldBallProvider::rollsIntoGoal(const Vector2f& position, const Vector2f& velocity, float goalLineX) const
{
  if(velocity.norm() < minRollingSpeed || velocity.x() == 0.f || (goalLineX - position.x()) / velocity.x() <= 0.f)
    return false;
  const Vector2f end = endPosition(position, velocity);
  if((end.x() - goalLineX) * (position.x() - goalLineX) > 0.f)
    return false; // stops before the goal line
  const float y = position.y() + velocity.y() * (goalLineX - position.x()) / velocity.x();
  return y < theFieldDimensions.yPosLeftGoal && y > theFieldDimensions.yPosRightGoal;
}

void FieldBallProvider::update(FieldBall& fieldBall)
{
  const Vector2f& position = theBallModel.estimate.position;
  const Vector2f& velocity = theBallModel.estimate.velocity;
  const PoseTransform toField(theRobotPose), toRobot(theRobotPose.inversePose); // one sine and cosine each for all points
  fieldBall.positionRelative = position;
  fieldBall.positionOnField = toField * position;
  fieldBall.endPositionRelative = endPosition(position, velocity);
  fieldBall.endPositionOnField = toField * fieldBall.endPositionRelative;
  fieldBall.positionOnFieldClipped = fieldBall.positionOnField;
  theFieldDimensions.clipToField(fieldBall.positionOnFieldClipped);
  fieldBall.positionRelativeClipped = toRobot * fieldBall.positionOnFieldClipped;

  fieldBall.teamPositionOnField = theTeamBallModel.position;
  fieldBall.teamPositionRelative = toRobot * theTeamBallModel.position;
  fieldBall.teamEndPositionOnField = endPosition(theTeamBallModel.position, theTeamBallModel.velocity);
  fieldBall.teamEndPositionRelative = toRobot * fieldBall.teamEndPositionOnField;

  fieldBall.timeSinceBallWasSeen = theFrameInfo.getTimeSince(theBallModel.timeWhenLastSeen);
  fieldBall.timeSinceBallDisappeared = theFrameInfo.getTimeSince(theBallModel.timeWhenDisappeared);
  fieldBall.timeSinceTeamBallWasValid = theFrameInfo.getTimeSince(theTeamBallModel.timeWhenLastValid);

  const Vector2f velocityOnField = toField.rotate(velocity);
  fieldBall.isRollingTowardsOpponentGoal = rollsIntoGoal(fieldBall.positionOnField, velocityOnField, theFieldDimensions.xPosOpponentGroundLine);
  fieldBall.isRollingTowardsOwnGoal = rollsIntoGoal(fieldBall.positionOnField, velocityOnField, theFieldDimensions.xPosOwnGroundLine);

  const Vector2f& p = fieldBall.positionOnField;
  fieldBall.isInsideOwnPenaltyArea = p.x() >= theFieldDimensions.xPosOwnGroundLine && p.x() <= theFieldDimensions.xPosOwnPenaltyArea &&
    p.y() >= theFieldDimensions.yPosRightPenaltyArea && p.y() <= theFieldDimensions.yPosLeftPenaltyArea;
  if(fieldBall.isInsideOwnPenaltyArea)
    fieldBall.distanceToOwnPenaltyArea = 0.f;
  else
  {
    const float dx = std::max({theFieldDimensions.xPosOwnGroundLine - p.x(), p.x() - theFieldDimensions.xPosOwnPenaltyArea, 0.f});
    const float dy = std::max({theFieldDimensions.yPosRightPenaltyArea - p.y(), p.y() - theFieldDimensions.yPosLeftPenaltyArea, 0.f});
    fieldBall.distanceToOwnPenaltyArea = std::sqrt(dx * dx + dy * dy);
  }

  // Where and when the ball crosses the robot's y axis (x = 0 in robot coordinates).
  fieldBall.intersectionPositionWithOwnYAxis = Vector2f::Zero();
  fieldBall.timeUntilIntersectsOwnYAxis = FLT_MAX;
  if(velocity.x() < 0.f && position.x() > 0.f && velocity.norm() >= minRollingSpeed)
  {
    const float time = -position.x() / velocity.x(); // s, ignoring the deceleration
    const Vector2f end = fieldBall.endPositionRelative;
    if(end.x() <= 0.f)
    {
      fieldBall.intersectionPositionWithOwnYAxis = Vector2f(0.f, position.y() + velocity.y() * time);
      fieldBall.timeUntilIntersectsOwnYAxis = time;
    }
  }
}
