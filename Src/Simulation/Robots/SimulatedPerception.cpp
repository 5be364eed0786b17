/**
 * @file Simulation/Robots/SimulatedPerception.cpp
 */

#include "SimulatedPerception.h"
#include "Simulation/World/SimPhysics.h"
#include "Tools/Math/BHMath.h"
#include <algorithm>
#include <bitset>
#include <cmath>

bool SimulatedPerception::canSee(const SimModel& model, const WorldState& state, const Vector2f& ball) const
{
  return canSee(model, state, ball, PoseTransform::inverseOf(state.robots[robot].pose));
}

bool SimulatedPerception::canSee(const SimModel& model, const WorldState& state, const Vector2f& ball, const PoseTransform& toRobot) const
{
  const SimRobotState& self = state.robots[robot];
  if(self.phase == SimRobotState::offField)
    return false;
  if(model.perception.oracle)
    return true;
  if(self.phase == SimRobotState::fallen)
    return false;
  const Vector2f relative = toRobot * ball;
  const float distance = relative.norm();
  if(distance > model.perception.ballMaxDistance)
    return false;
  if(std::abs(Angle::normalize(std::atan2(relative.y(), relative.x()) - self.headPan)) > model.perception.ballHalfFieldOfView && distance > model.robot.radius)
    return false;
  // Hidden behind another robot: the sight line passes through its footprint.
  const Vector2f from = self.pose.translation;
  const Vector2f line = ball - from;
  const float length2 = line.squaredNorm();
  for(int i = 0; i < state.robotCount; ++i)
  {
    const SimRobotState& other = state.robots[i];
    if(i == robot || other.phase == SimRobotState::offField || length2 < 1.f)
      continue;
    const float t = (other.pose.translation - from).dot(line) / length2;
    if(t <= 0.f || t >= 1.f)
      continue;
    if((from + line * t - other.pose.translation).squaredNorm() < sqr(model.robot.radius * 0.8f))
      return false;
  }
  return true;
}

float SimulatedPerception::correlated(float error, float sigma)
{
  return noiseDecay * error + noiseInnovation * random.normal(sigma);
}

void SimulatedPerception::update(const SimModel& model, const WorldState& state, const SimBallState& delayedBall, RobotPose& robotPose, BallModel& ballModel, ObstacleModel& obstacleModel)
{
  const SimRobotState& self = state.robots[robot];
  const bool oracle = model.perception.oracle;
  const float frameSeconds = lastUpdate == 0 ? 10.f : static_cast<float>(state.time - lastUpdate) / 1000.f; // the first frame draws from the stationary distribution
  lastUpdate = std::max(1u, state.time);
  noiseDecay = std::exp(-frameSeconds / std::max(1e-3f, model.perception.noiseTimeConstant));
  noiseInnovation = std::sqrt(std::max(0.f, 1.f - noiseDecay * noiseDecay));
  if(!oracle)
  {
    poseError.x() = correlated(poseError.x(), model.perception.poseNoise);
    poseError.y() = correlated(poseError.y(), model.perception.poseNoise);
    rotationError = correlated(rotationError, model.perception.rotationNoise);
  }
  const Pose2f own = SimModel::teamToWorld(model.robots[robot].team).inverse() * self.pose;
  robotPose.translation = own.translation + (oracle ? Vector2f::Zero() : poseError);
  robotPose.rotation = Angle::normalize(own.rotation + (oracle ? 0.f : rotationError));
  robotPose.quality = RobotPose::superb;
  robotPose.covariance = Matrix3f::Identity() * (oracle ? 1.f : sqr(model.perception.poseNoise));
  robotPose.timestampLastJump = 0;
  robotPose.onRead(); // inversePose
  const PoseTransform toRobot = PoseTransform::inverseOf(self.pose); // one sine and cosine for the ball and every robot seen
  updateBall(model, state, oracle ? state.ball : delayedBall, toRobot, ballModel);
  updateObstacles(model, state, toRobot, obstacleModel);
}

void SimulatedPerception::updateBall(const SimModel& model, const WorldState& state, const SimBallState& ball, const PoseTransform& toRobot, BallModel& ballModel)
{
  const SimRobotState& self = state.robots[robot];
  const SimPerceptionParameters& p = model.perception;
  const bool seen = canSee(model, state, ball.position, toRobot);
  seenHistory = ((seenHistory << 1) | (seen ? 1u : 0u)) & 0x3ffu;
  if(seen)
  {
    const float distance = (ball.position - self.pose.translation).norm();
    const float sigma = p.oracle ? 0.f : p.ballNoise + p.ballNoisePerDistance * distance;
    estimatePosition = ball.position + Vector2f(random.normal(sigma), random.normal(sigma));
    estimateVelocity = ball.velocity + (p.oracle ? Vector2f::Zero() : Vector2f(random.normal(p.ballVelocityNoise), random.normal(p.ballVelocityNoise)));
    estimateTime = state.time;
    hasEstimate = true;
    ballModel.timeWhenLastSeen = state.time;
    ballModel.lastPerception = toRobot * estimatePosition;
  }
  else if(hasEstimate)
  {
    // Not seen: the estimate rolls on as B-Human's ball model predicts it.
    SimPhysics::roll(model, estimatePosition, estimateVelocity, static_cast<float>(state.time - estimateTime) / 1000.f);
    estimateTime = state.time;
    if(canSee(model, state, estimatePosition, toRobot) && state.time > ballModel.timeWhenLastSeen + 200)
      ballModel.timeWhenDisappeared = state.time;
  }
  if(!hasEstimate)
    return;
  ballModel.estimate.position = toRobot * estimatePosition;
  ballModel.estimate.velocity = estimateVelocity.rotated(-self.pose.rotation);
  ballModel.estimate.radius = model.ballRadius;
  ballModel.seenPercentage = static_cast<unsigned char>(std::bitset<10>(seenHistory).count() * 10);
}

void SimulatedPerception::updateObstacles(const SimModel& model, const WorldState& state, const PoseTransform& toRobot, ObstacleModel& obstacleModel)
{
  const SimRobotState& self = state.robots[robot];
  const SimPerceptionParameters& p = model.perception;
  obstacleModel.obstacles.clear();
  if(self.phase == SimRobotState::offField)
    return;
  const int team = model.robots[robot].team;
  for(int i = 0; i < state.robotCount; ++i)
  {
    const SimRobotState& other = state.robots[i];
    if(i == robot || other.phase == SimRobotState::offField)
      continue;
    Vector2f relative = toRobot * other.pose.translation;
    const float distance = relative.norm();
    if(!p.oracle && distance > p.obstacleMaxDistance)
      continue;
    if(!p.oracle)
    {
      Vector2f& error = obstacleErrors[i];
      error.x() = correlated(error.x(), p.obstacleNoise);
      error.y() = correlated(error.y(), p.obstacleNoise);
      relative += error;
    }
    const bool known = p.oracle || distance < p.obstacleTeamDistance;
    const bool fallen = other.phase == SimRobotState::fallen;
    Obstacle::Type type = Obstacle::someRobot;
    if(known)
      type = model.robots[i].team == team ? (fallen ? Obstacle::fallenTeammate : Obstacle::teammate) : (fallen ? Obstacle::fallenOpponent : Obstacle::opponent);
    else if(fallen)
      type = Obstacle::fallenSomeRobot;
    const float length = relative.norm();
    const Vector2f side = length > 1.f ? Vector2f(Vector2f(-relative.y(), relative.x()) * (model.robot.radius / length)) : Vector2f(0.f, model.robot.radius);
    const Vector2f velocity = toRobot.rotate(other.velocity);
    obstacleModel.obstacles.emplace_back(Matrix2f::Identity() * sqr(std::max(1.f, p.obstacleNoise)), relative, relative + side, relative - side, velocity / 1000.f, state.time, type);
  }
}
