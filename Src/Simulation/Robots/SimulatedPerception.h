/**
 * @file Simulation/Robots/SimulatedPerception.h
 *
 * What one robot perceives of the world, as its modelling modules would provide it on a real
 * NAO: its RobotPose (field frame of its team, small noise), its BallModel (the ball seen
 * only within range and the field of view around the head's pan angle, not hidden behind
 * another robot, with distance-dependent noise and latency; otherwise the last estimate rolled
 * on), and its ObstacleModel (other robots within range, noisy, told teammate or opponent when
 * near). The pose and obstacle errors are correlated in time (first-order Gauss-Markov with
 * time constant noiseTimeConstant), as the output of B-Human's filters is, not independent per
 * frame. With the oracle setting everything is ground truth. Each robot has its own random
 * generator, so perception never changes the world's random sequence.
 */

#pragma once

#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/ObstacleModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Simulation/World/SimModel.h"
#include "Tools/Math/PoseTransform.h"
#include "Simulation/World/WorldState.h"
#include <array>

class SimulatedPerception
{
public:
  SimulatedPerception(int robot, std::uint64_t seed) : robot(robot), random(seed) { obstacleErrors.fill(Vector2f::Zero()); }

  /**
   * Updates the representations for the current frame.
   * @param delayedBall The true ball as it was ballLatency ms ago (position, velocity; world).
   */
  void update(const SimModel& model, const WorldState& state, const SimBallState& delayedBall, RobotPose& robotPose, BallModel& ballModel, ObstacleModel& obstacleModel);

  /** A new random generator; the errors and the estimate are kept (MatchSnapshot's continuations). */
  void reseed(std::uint64_t seed) { random.reseed(seed); }

  /** Whether the robot would see a ball at this world position now (range, field of view, occlusion). */
  bool canSee(const SimModel& model, const WorldState& state, const Vector2f& ball) const;

private:
  /** toRobot: the inverse of the robot's true pose (world to robot frame). */
  void updateBall(const SimModel& model, const WorldState& state, const SimBallState& ball, const PoseTransform& toRobot, BallModel& ballModel);
  void updateObstacles(const SimModel& model, const WorldState& state, const PoseTransform& toRobot, ObstacleModel& obstacleModel);
  bool canSee(const SimModel& model, const WorldState& state, const Vector2f& ball, const PoseTransform& toRobot) const;

  /** Moves a correlated error one frame on: e = a e + sqrt(1 - a^2) sigma n, a = exp(-frame's seconds / time constant). */
  float correlated(float error, float sigma);

  int robot;
  SimRandom random;
  unsigned lastUpdate = 0;
  Vector2f poseError = Vector2f::Zero();
  float rotationError = 0.f;
  std::array<Vector2f, maxSimRobots> obstacleErrors; /**< Zeroed in the constructor (Eigen does not initialise). */
  float noiseDecay = 0.f; /**< a of correlated() in this frame */
  float noiseInnovation = 1.f; /**< sqrt(1 - a^2) of correlated() in this frame */
  bool hasEstimate = false;
  Vector2f estimatePosition = Vector2f::Zero(); /**< The last estimate in the world frame. */
  Vector2f estimateVelocity = Vector2f::Zero();
  unsigned estimateTime = 0;
  int seenFrames = 0; /**< Of the last 10 frames (for seenPercentage). */
  unsigned seenHistory = 0;
};
