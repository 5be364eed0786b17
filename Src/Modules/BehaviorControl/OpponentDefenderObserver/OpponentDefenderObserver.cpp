/**
 * @file Modules/BehaviorControl/OpponentDefenderObserver/OpponentDefenderObserver.cpp
 *
 * @author mcsda
 */

#include "OpponentDefenderObserver.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include <algorithm>
#include <cmath>
#include <limits>

MAKE_MODULE(OpponentDefenderObserver, behaviorControl);

DefenderAction::Action OpponentDefenderObserver::classify(const Vector2f& velocity, float standSpeed)
{
  if(velocity.norm() < standSpeed)
    return DefenderAction::stand;
  if(std::abs(velocity.x()) >= std::abs(velocity.y()))
    return velocity.x() > 0.f ? DefenderAction::moveUp : DefenderAction::moveDown;
  return velocity.y() > 0.f ? DefenderAction::moveLeft : DefenderAction::moveRight;
}

Vector2f OpponentDefenderObserver::fitVelocity(const std::vector<unsigned>& times, const std::vector<Vector2f>& positions)
{
  const std::size_t n = times.size();
  if(n < 2)
    return Vector2f::Zero();
  double meanT = 0.0;
  Vector2f meanP = Vector2f::Zero();
  for(std::size_t i = 0; i < n; ++i)
  {
    meanT += static_cast<double>(times[i] - times[0]);
    meanP += positions[i];
  }
  meanT /= static_cast<double>(n);
  meanP /= static_cast<float>(n);
  double varT = 0.0;
  Vector2f cov = Vector2f::Zero();
  for(std::size_t i = 0; i < n; ++i)
  {
    const double dt = static_cast<double>(times[i] - times[0]) - meanT;
    varT += dt * dt;
    cov += (positions[i] - meanP) * static_cast<float>(dt);
  }
  return varT > 0.0 ? Vector2f(cov / static_cast<float>(varT) * 1000.f) : Vector2f::Zero();
}

bool OpponentDefenderObserver::findDefender(Vector2f& position, Vector2f& inOdometry)
{
  std::vector<Vector2f> opponents;
  std::vector<Vector2f> relative;
  for(const Obstacle& obstacle : theObstacleModel.obstacles)
    if(obstacle.type == Obstacle::opponent || obstacle.type == Obstacle::fallenOpponent)
    {
      const Vector2f onField = theRobotPose * obstacle.center;
      if(onField.x() > theFieldDimensions.xPosHalfWayLine)
      {
        opponents.push_back(onField);
        relative.push_back(obstacle.center);
      }
    }
  if(opponents.empty())
    return false;
  // Identify: the opponent nearest to its goal is the goalkeeper if it is close to it; the defender is the nearest of the others.
  const Vector2f goal(theFieldDimensions.xPosOpponentGroundLine, 0.f);
  std::vector<std::size_t> order(opponents.size());
  for(std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return (opponents[a] - goal).squaredNorm() < (opponents[b] - goal).squaredNorm(); });
  const bool keeperSeen = (opponents[order.front()] - goal).norm() < keeperDistance;
  if(requireGoalkeeper && !keeperSeen)
    return false; // without the goalkeeper in sight, the nearest robot may be anybody
  // The defender guards the line from the ball to its goal: the nearest other opponent close to it.
  const bool ownBall = theFieldBall.timeSinceBallWasSeen < ballSeenTimeout;
  const Vector2f ball = ownBall ? theFieldBall.positionOnField : theFieldBall.teamPositionOnField;
  for(std::size_t k = keeperSeen ? 1 : 0; k < order.size(); ++k)
    if(distanceToSegment(opponents[order[k]], ball, goal) < maxLineDistance)
    {
      position = opponents[order[k]];
      inOdometry = theOdometryData * relative[order[k]];
      return true;
    }
  return false;
}

float OpponentDefenderObserver::distanceToSegment(const Vector2f& point, const Vector2f& a, const Vector2f& b)
{
  const Vector2f ab = b - a;
  const float length2 = ab.squaredNorm();
  const float t = length2 > 0.f ? std::max(0.f, std::min(1.f, (point - a).dot(ab) / length2)) : 0.f;
  return (a + ab * t - point).norm();
}

void OpponentDefenderObserver::startPeriod()
{
  periodStart = theFrameInfo.time;
  periodValid = tracking && theGameInfo.state == STATE_PLAYING;
  times.clear();
  positions.clear();
  distanceSum = 0.f;
  const bool ownBall = theFieldBall.timeSinceBallWasSeen < ballSeenTimeout;
  startFeatures.ball = ownBall ? theFieldBall.positionOnField : theFieldBall.teamPositionOnField;
  startFeatures.ballVelocity = ownBall ? Vector2f(theBallModel.estimate.velocity.rotated(theRobotPose.rotation)) : Vector2f::Zero();
}

void OpponentDefenderObserver::update(DefenderDemonstrations& demonstrations)
{
  Vector2f position, inOdometry;
  const bool seen = findDefender(position, inOdometry);
  if(seen)
  {
    // A jump means another robot now fits the rule better: a new identity, this period does not count.
    if(!tracking || (position - lastPosition).norm() > trackingDistance)
      periodValid = false;
    tracking = true;
    lastPosition = position;
    timeWhenLastSeen = theFrameInfo.time;
  }
  else if(tracking && static_cast<int>(theFrameInfo.time - timeWhenLastSeen) > lostTimeout)
  {
    tracking = false;
    periodValid = false;
  }
  if(theGameInfo.state != STATE_PLAYING)
    periodValid = false;
  demonstrations.observing = tracking;
  demonstrations.opponentDefender = lastPosition;

  if(times.empty() && periodStart == 0)
    startPeriod();
  if(seen)
  {
    if(times.empty())
      startFeatures.robot = position;
    times.push_back(theFrameInfo.time);
    positions.push_back(inOdometry);
    distanceSum += (position - theRobotPose.translation).norm();
  }
  if(static_cast<int>(theFrameInfo.time - periodStart) < decisionPeriod)
    return;

  if(periodValid && static_cast<int>(times.size()) >= minSamples)
  {
    // Fitted in the odometry frame, turned into the field frame with the current estimate.
    const Vector2f velocity = fitVelocity(times, positions).rotated(theRobotPose.rotation - theOdometryData.rotation);
    // The opponent's own frame is ours turned by half a turn.
    const DefenderAction::Action observed = classify(-velocity, standSpeed);
    DefenderDemonstration demonstration;
    demonstration.features = mirrorState ? startFeatures.mirrored() : startFeatures;
    demonstration.action = static_cast<std::size_t>(observed) < actionMapping.size() ? actionMapping[observed] : observed;
    demonstration.start = periodStart;
    demonstration.end = theFrameInfo.time;
    demonstration.velocity = mirrorState ? Vector2f(-velocity) : velocity;
    demonstration.distance = distanceSum / static_cast<float>(times.size());
    demonstrations.latest = demonstration;
    ++demonstrations.count;
  }
  startPeriod();
  if(seen)
  {
    startFeatures.robot = position;
    times.push_back(theFrameInfo.time);
    positions.push_back(inOdometry);
    distanceSum += (position - theRobotPose.translation).norm();
  }
}
