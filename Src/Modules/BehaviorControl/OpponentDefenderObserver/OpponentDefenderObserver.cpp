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

float OpponentDefenderObserver::classMargin(const Vector2f& velocity, float standSpeed)
{
  const float speed = velocity.norm();
  if(speed < standSpeed)
    return standSpeed - speed;
  const float x = std::abs(velocity.x()), y = std::abs(velocity.y());
  return std::min(speed - standSpeed, (std::max(x, y) - std::min(x, y)) / std::sqrt(2.f));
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

Vector2f OpponentDefenderObserver::fitPosition(const std::vector<unsigned>& times, const std::vector<Vector2f>& positions, unsigned time)
{
  const std::size_t n = times.size();
  if(n == 0)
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
  const double dt = (static_cast<double>(time) - static_cast<double>(times[0]) - meanT) / 1000.0;
  return meanP + fitVelocity(times, positions) * static_cast<float>(dt);
}

float OpponentDefenderObserver::distanceToSegment(const Vector2f& point, const Vector2f& a, const Vector2f& b)
{
  const Vector2f ab = b - a;
  const float length2 = ab.squaredNorm();
  const float t = length2 > 0.f ? std::max(0.f, std::min(1.f, (point - a).dot(ab) / length2)) : 0.f;
  return (a + ab * t - point).norm();
}

int OpponentDefenderObserver::identify() const
{
  std::vector<int> opponents;
  for(std::size_t i = 0; i < theObstacleModel.obstacles.size(); ++i)
  {
    const Obstacle& obstacle = theObstacleModel.obstacles[i];
    if((obstacle.type == Obstacle::opponent || obstacle.type == Obstacle::fallenOpponent) &&
      (theRobotPose * obstacle.center).x() > theFieldDimensions.xPosHalfWayLine)
      opponents.push_back(static_cast<int>(i));
  }
  if(opponents.empty())
    return -1;
  // The opponent nearest to its goal is the goalkeeper if it is close to it; the defender is the nearest of the others.
  const Vector2f goal(theFieldDimensions.xPosOpponentGroundLine, 0.f);
  const auto onField = [&](int i) { return Vector2f(theRobotPose * theObstacleModel.obstacles[i].center); };
  std::sort(opponents.begin(), opponents.end(), [&](int a, int b) { return (onField(a) - goal).squaredNorm() < (onField(b) - goal).squaredNorm(); });
  const bool keeperSeen = (onField(opponents.front()) - goal).norm() < keeperDistance;
  if(requireGoalkeeper && !keeperSeen)
    return -1; // without the goalkeeper in sight, the nearest robot may be anybody
  // The defender guards the line from the ball to its goal: the nearest other opponent close to it.
  const bool ownBall = theFieldBall.timeSinceBallWasSeen < ballSeenTimeout;
  const Vector2f ball = ownBall ? theFieldBall.positionOnField : theFieldBall.teamPositionOnField;
  for(std::size_t k = keeperSeen ? 1 : 0; k < opponents.size(); ++k)
    if(distanceToSegment(onField(opponents[k]), ball, goal) < maxLineDistance)
    {
      // A robot too far away to be told apart that fits the rule better may be the defender.
      const float candidate = (onField(opponents[k]) - goal).norm();
      for(const Obstacle& obstacle : theObstacleModel.obstacles)
        if(obstacle.type == Obstacle::someRobot || obstacle.type == Obstacle::fallenSomeRobot)
        {
          const Vector2f other = theRobotPose * obstacle.center;
          const float toGoal = (other - goal).norm();
          if(toGoal < candidate && toGoal >= keeperDistance && distanceToSegment(other, ball, goal) < maxLineDistance)
            return -1;
        }
      return opponents[k];
    }
  return -1;
}

bool OpponentDefenderObserver::track()
{
  const int identified = identify();
  if(tracking && static_cast<int>(theFrameInfo.time - timeWhenLastSeen) > lostTimeout)
    tracking = false;
  int associated = -1;
  if(tracking)
  {
    // The nearest obstacle that is not a teammate, unless another one is about as near.
    float best = std::numeric_limits<float>::max(), second = best;
    for(std::size_t i = 0; i < theObstacleModel.obstacles.size(); ++i)
    {
      const Obstacle& obstacle = theObstacleModel.obstacles[i];
      if(obstacle.type == Obstacle::teammate || obstacle.type == Obstacle::fallenTeammate || obstacle.type == Obstacle::goalpost)
        continue;
      const float distance = (Vector2f(theOdometryData * obstacle.center) - lastInOdometry).norm();
      if(distance < best)
      {
        second = best;
        best = distance;
        associated = static_cast<int>(i);
      }
      else if(distance < second)
        second = distance;
    }
    if(best > associationDistance)
      associated = -1;
    else if(second < best + ambiguityDistance)
    {
      associated = -1;
      tracking = false; // two robots close together: which one is it now?
    }
  }
  if(identified >= 0 && identified != associated)
  {
    // Newly identified, or the rule points at another robot than the track: a new track starts there.
    tracking = true;
    ++trackNumber;
    associated = identified;
  }
  if(associated < 0)
    return false;
  const Obstacle& obstacle = theObstacleModel.obstacles[associated];
  lastInOdometry = theOdometryData * obstacle.center;
  lastOnField = theRobotPose * obstacle.center;
  timeWhenLastSeen = theFrameInfo.time;
  observations.push_back({theFrameInfo.time, lastInOdometry, trackNumber, associated == identified});
  return true;
}

DefenderFeatures OpponentDefenderObserver::ballFeatures() const
{
  DefenderFeatures features;
  const bool ownBall = theFieldBall.timeSinceBallWasSeen < ballSeenTimeout;
  features.ball = ownBall ? theFieldBall.positionOnField : theFieldBall.teamPositionOnField;
  features.ballVelocity = ownBall ? Vector2f(theBallModel.estimate.velocity.rotated(theRobotPose.rotation)) : Vector2f::Zero();
  return features;
}

void OpponentDefenderObserver::beginPeriod()
{
  periodStart = theFrameInfo.time;
  periodPlaying = theGameInfo.state == STATE_PLAYING;
  startFeatures = ballFeatures();
  distanceSum = 0.f;
  distanceCount = 0;
}

bool OpponentDefenderObserver::recognise(const Period& period, DefenderDemonstration& demonstration) const
{
  if(!period.playing)
    return false;
  const unsigned from = period.start > static_cast<unsigned>(windowMargin) ? period.start - windowMargin : 0u;
  const unsigned to = period.end + windowMargin;
  std::vector<unsigned> times;
  std::vector<Vector2f> positions;
  int trackOfWindow = -1, identifiedCount = 0;
  for(const Observation& observation : observations)
  {
    if(observation.time < from || observation.time > to)
      continue;
    if(trackOfWindow >= 0 && observation.track != trackOfWindow)
      return false; // not one track throughout
    if(!times.empty() && static_cast<int>(observation.time - times.back()) > maxGap)
      return false;
    trackOfWindow = observation.track;
    identifiedCount += observation.identified ? 1 : 0;
    times.push_back(observation.time);
    positions.push_back(observation.inOdometry);
  }
  if(static_cast<int>(times.size()) < std::max(2, minSamples) || static_cast<int>(times.front() - from) > maxGap ||
    static_cast<int>(to - times.back()) > maxGap)
    return false;
  const float identifiedShare = static_cast<float>(identifiedCount) / static_cast<float>(times.size());
  if(identifiedShare < minIdentified)
    return false; // mostly followed beyond the range in which the rule can tell the defender
  // Fitted in the odometry frame, turned into the field frame with the current estimate.
  const Vector2f velocity = fitVelocity(times, positions).rotated(theRobotPose.rotation - theOdometryData.rotation);
  // The opponent's own frame is ours turned by half a turn.
  const DefenderAction::Action observed = classify(-velocity, standSpeed);
  if(classMargin(velocity, standSpeed) < (observed == DefenderAction::stand ? standMargin : moveMargin))
    return false; // too close to a class border for the estimate's uncertainty
  DefenderFeatures features = period.features;
  const Pose2f odometryToField = Pose2f(theRobotPose) * Pose2f(theOdometryData).inverse();
  features.robot = odometryToField * fitPosition(times, positions, period.start);
  demonstration.features = mirrorState ? features.mirrored() : features;
  demonstration.action = static_cast<std::size_t>(observed) < actionMapping.size() ? actionMapping[observed] : observed;
  demonstration.start = period.start;
  demonstration.end = period.end;
  demonstration.velocity = mirrorState ? Vector2f(-velocity) : velocity;
  demonstration.distance = period.distance;
  demonstration.identified = identifiedShare;
  return true;
}

void OpponentDefenderObserver::update(DefenderDemonstrations& demonstrations)
{
  const bool seen = track();
  demonstrations.observing = tracking;
  demonstrations.opponentDefender = lastOnField;

  if(!started)
  {
    started = true;
    beginPeriod();
  }
  if(theGameInfo.state != STATE_PLAYING)
    periodPlaying = false;
  if(seen)
  {
    distanceSum += (lastOnField - theRobotPose.translation).norm();
    ++distanceCount;
  }
  if(static_cast<int>(theFrameInfo.time - periodStart) >= decisionPeriod)
  {
    pending.push_back({periodStart, theFrameInfo.time, periodPlaying, startFeatures, distanceCount ? distanceSum / static_cast<float>(distanceCount) : 0.f});
    beginPeriod();
  }

  // Periods whose fit window is complete.
  while(!pending.empty() && static_cast<int>(theFrameInfo.time - pending.front().end) >= windowMargin)
  {
    DefenderDemonstration demonstration;
    if(recognise(pending.front(), demonstration))
    {
      demonstrations.latest = demonstration;
      ++demonstrations.count;
    }
    pending.erase(pending.begin());
  }
  const unsigned keep = static_cast<unsigned>(decisionPeriod + 2 * windowMargin + 1000);
  while(!observations.empty() && observations.front().time + keep < theFrameInfo.time)
    observations.erase(observations.begin());
}
