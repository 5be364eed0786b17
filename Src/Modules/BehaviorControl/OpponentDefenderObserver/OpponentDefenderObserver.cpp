/**
 * @file Modules/BehaviorControl/OpponentDefenderObserver/OpponentDefenderObserver.cpp
 *
 * @author mcsda
 */

#include "OpponentDefenderObserver.h"
#include "Tools/BehaviorControl/ClippedParameter.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Debugging/Debugging.h"
#include "Tools/Math/PoseTransform.h"
#include <algorithm>
#include <cmath>
#include <limits>

MAKE_MODULE(OpponentDefenderObserver, behaviorControl);

namespace
{
  template<typename T> void clip(const char* name, T& value, const char* unit, T min, T max = std::numeric_limits<T>::max())
  {
    ClippedParameter::clip("OpponentDefenderObserver", name, value, unit, min, max);
  }
}

OpponentDefenderObserver::OpponentDefenderObserver()
{
  clip("standSpeed", standSpeed, " mm/s", 0.f);
  clip("keeperDistance", keeperDistance, " mm", 0.f);
  clip("teammateDistance", teammateDistance, " mm", 0.f);
  clip("teammateTimeout", teammateTimeout, " ms", 0);
  clip("keeperGap", keeperGap, " mm", 0.f);
  clip("maxLineDistance", maxLineDistance, " mm", 0.f);
  clip("bandDistance", bandDistance, " mm", 0.f);
  clip("goalGap", goalGap, " mm", 0.f);
  clip("associationDistance", associationDistance, " mm", 0.f);
  clip("ambiguityDistance", ambiguityDistance, " mm", 0.f);
  clip("evidenceTimeConstant", evidenceTimeConstant, " s", 0.f);
  clip("contraryEvidenceWeight", contraryEvidenceWeight, "", 0.f);
  clip("minEvidence", minEvidence, " s", 0.f);
  clip("evidenceDominance", evidenceDominance, "", 1.f);
  clip("lostTimeout", lostTimeout, " ms", 0);
  clip("windowMargin", windowMargin, " ms", 0);
  clip("minSamples", minSamples, "", 2); // a slope needs two observations
  clip("maxGap", maxGap, " ms", 0);
  clip("minIdentified", minIdentified, "", 0.f, 1.f);
  clip("standMargin", standMargin, " mm/s", 0.f);
  clip("moveMargin", moveMargin, " mm/s", 0.f);
  clip("ballSeenTimeout", ballSeenTimeout, " ms", 0);
  if(actionMapping.size() != static_cast<std::size_t>(DefenderAction::numOfActions))
    OUTPUT_ERROR("OpponentDefenderObserver: actionMapping has " << static_cast<int>(actionMapping.size()) << " entries, must have one for each of the "
                                                                << static_cast<int>(DefenderAction::numOfActions) << " actions; using the identity mapping");
  actionMapping = usableActionMapping(actionMapping);
}

std::vector<DefenderAction::Action> OpponentDefenderObserver::usableActionMapping(const std::vector<DefenderAction::Action>& mapping)
{
  if(mapping.size() == static_cast<std::size_t>(DefenderAction::numOfActions))
    return mapping;
  std::vector<DefenderAction::Action> identity;
  for(int action = 0; action < DefenderAction::numOfActions; ++action)
    identity.push_back(static_cast<DefenderAction::Action>(action));
  return identity;
}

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

bool OpponentDefenderObserver::nearTeammate(const Vector2f& onField) const
{
  for(const Vector2f& teammate : teammatesNow)
    if((teammate - onField).norm() < teammateDistance)
      return true;
  return false;
}

int OpponentDefenderObserver::identify() const
{
  // The robots in the opponent half that may be opponents: those told opponents, and those too far away to be told apart.
  const Vector2f goal(theFieldDimensions.xPosOpponentGroundLine, 0.f);
  std::vector<Candidate>& candidates = identifyCandidates;
  candidates.clear();
  teammatesNow.clear(); // where the teammates that count are, once for all obstacles
  for(const Teammate& teammate : theTeamData.teammates)
    if(!teammate.isPenalized && static_cast<int>(theFrameInfo.time - teammate.timeWhenLastPacketReceived) <= teammateTimeout)
      teammatesNow.push_back(teammate.getEstimatedPosition(theFrameInfo.time));
  for(std::size_t i = 0; i < theObstacleModel.obstacles.size(); ++i)
  {
    const Obstacle& obstacle = theObstacleModel.obstacles[i];
    bool known = obstacle.type == Obstacle::opponent || obstacle.type == Obstacle::fallenOpponent;
    if(!known && obstacle.type != Obstacle::someRobot && obstacle.type != Obstacle::fallenSomeRobot)
      continue;
    const Vector2f& onField = obstaclesOnField[i];
    if(!known)
    {
      // A robot too far away to be told apart is a teammate if one says it is there, else an opponent.
      if(nearTeammate(onField))
        continue;
      known = resolveWithTeamData;
    }
    if(onField.x() > theFieldDimensions.xPosHalfWayLine)
      candidates.push_back({static_cast<int>(i), onField, (onField - goal).norm(), known});
  }
  if(candidates.empty())
    return -1;
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.toGoal < b.toGoal; });
  // The robot nearest to the goal is the goalkeeper if it is an opponent close to it, and clearly nearer than the next one.
  const bool keeperSeen = candidates.front().known && candidates.front().toGoal < keeperDistance;
  if(requireGoalkeeper && !keeperSeen)
    return -1; // without the goalkeeper in sight, the nearest robot may be anybody
  const std::size_t first = keeperSeen ? 1 : 0;
  if(keeperSeen && candidates.size() > first && candidates[first].toGoal < candidates.front().toGoal + keeperGap)
    return -1; // the goalkeeper has come out: which of the two is it?
  // The defender guards the line from the ball to its goal: the robot nearest to the goal in the band around that line,
  // on the line itself, and clearly nearer than every other robot in the band (a supporter or the striker).
  const bool ownBall = theFieldBall.timeSinceBallWasSeen < ballSeenTimeout;
  const Vector2f ball = ownBall ? theFieldBall.positionOnField : theFieldBall.teamPositionOnField;
  const Candidate* defender = nullptr;
  for(std::size_t k = first; k < candidates.size(); ++k)
  {
    const Candidate& candidate = candidates[k];
    if(distanceToSegment(candidate.onField, ball, goal) >= bandDistance)
      continue;
    if(defender)
    {
      if(candidate.toGoal < defender->toGoal + goalGap)
        return -1;
      break;
    }
    defender = &candidate;
  }
  if(!defender || !defender->known || distanceToSegment(defender->onField, ball, goal) >= maxLineDistance)
    return -1;
  return defender->index;
}

bool OpponentDefenderObserver::track()
{
  // Every obstacle in the field frame and in the odometry frame, with one sine and cosine of each pose.
  const PoseTransform toField(theRobotPose), toOdometry(theOdometryData);
  obstaclesOnField.clear();
  obstaclesInOdometry.clear();
  for(const Obstacle& obstacle : theObstacleModel.obstacles)
  {
    obstaclesOnField.push_back(toField * obstacle.center);
    obstaclesInOdometry.push_back(toOdometry * obstacle.center);
  }
  const int identified = identify();
  // Every obstacle that is not a teammate is followed (nearest neighbour in the odometry frame);
  // a track ends when it is lost or its association is ambiguous.
  tracks.erase(std::remove_if(tracks.begin(), tracks.end(), [&](const Track& t) { return static_cast<int>(theFrameInfo.time - t.lastSeen) > lostTimeout; }), tracks.end());
  const float dt = lastTrackUpdate ? static_cast<float>(theFrameInfo.time - lastTrackUpdate) / 1000.f : 0.f;
  lastTrackUpdate = theFrameInfo.time;
  const float decay = evidenceTimeConstant > 0.f ? std::exp(-dt / evidenceTimeConstant) : 0.f;
  std::vector<int>& candidates = trackCandidates;
  std::vector<Vector2f>& inOdometry = trackInOdometry;
  candidates.clear();
  inOdometry.clear();
  for(std::size_t i = 0; i < theObstacleModel.obstacles.size(); ++i)
  {
    const Obstacle& obstacle = theObstacleModel.obstacles[i];
    if(obstacle.type == Obstacle::teammate || obstacle.type == Obstacle::fallenTeammate || obstacle.type == Obstacle::goalpost)
      continue;
    candidates.push_back(static_cast<int>(i));
    inOdometry.push_back(obstaclesInOdometry[i]);
  }
  std::vector<char>& taken = trackTaken;
  taken.assign(candidates.size(), 0);
  std::vector<Track>& kept = keptTracks;
  kept.clear();
  for(Track& t : tracks)
  {
    t.obstacle = -1;
    t.evidence *= decay;
    float best = std::numeric_limits<float>::max(), second = best;
    int bestIndex = -1;
    for(std::size_t k = 0; k < candidates.size(); ++k)
    {
      const float distance = (inOdometry[k] - t.inOdometry).norm();
      if(distance < best)
      {
        second = best;
        best = distance;
        bestIndex = static_cast<int>(k);
      }
      else if(distance < second)
        second = distance;
    }
    if(bestIndex >= 0 && best <= associationDistance)
    {
      if(second < best + ambiguityDistance || taken[bestIndex])
        continue; // two robots close together: which one is it now?
      taken[bestIndex] = 1;
      t.obstacle = candidates[bestIndex];
      t.inOdometry = inOdometry[bestIndex];
      t.onField = obstaclesOnField[t.obstacle];
      t.lastSeen = theFrameInfo.time;
    }
    kept.push_back(t);
  }
  tracks.swap(kept);
  for(std::size_t k = 0; k < candidates.size(); ++k)
    if(!taken[k])
      tracks.push_back({++trackNumber, inOdometry[k], obstaclesOnField[candidates[k]], theFrameInfo.time, 0.f, candidates[k]});
  // Evidence: the time the identification rule pointed at a track, less the time it pointed at another one, forgotten slowly.
  if(identified >= 0)
    for(Track& t : tracks)
      t.evidence = t.obstacle == identified ? t.evidence + std::max(dt, 0.001f) : std::max(0.f, t.evidence - contraryEvidenceWeight * dt);
  // The defender is the track with clearly the most evidence.
  const Track* best = nullptr;
  float secondEvidence = 0.f;
  for(const Track& t : tracks)
    if(!best || t.evidence > best->evidence)
    {
      if(best)
        secondEvidence = std::max(secondEvidence, best->evidence);
      best = &t;
    }
    else
      secondEvidence = std::max(secondEvidence, t.evidence);
  tracking = best && best->evidence >= minEvidence && best->evidence >= evidenceDominance * secondEvidence;
  if(!tracking || best->obstacle < 0)
    return false;
  lastInOdometry = best->inOdometry;
  lastOnField = best->onField;
  observations.push_back({theFrameInfo.time, lastInOdometry, best->number, best->obstacle == identified});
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
  if(static_cast<int>(theFrameInfo.time - periodStart) >= theDefenderAction.decisionPeriod)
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
  const unsigned keep = static_cast<unsigned>(theDefenderAction.decisionPeriod + 2 * windowMargin + 1000);
  while(!observations.empty() && observations.front().time + keep < theFrameInfo.time)
    observations.erase(observations.begin());
}
