/**
 * @file Simulation/Robots/SimulatedPerception.h
 *
 * What one robot perceives of the world, as its modelling modules would provide it on a real
 * NAO: its RobotPose (field frame of its team, small noise), its BallModel (the ball seen
 * only within range and the field of view around the head's pan angle, not hidden behind
 * another robot, with distance-dependent noise and latency; otherwise the last estimate rolled
 * on), and its ObstacleModel (other robots within range, noisy, told teammate or opponent when
 * near). With the oracle setting everything is ground truth. Each robot has its own random
 * generator, so perception never changes the world's random sequence.
 */

#pragma once

#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/ObstacleModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Simulation/World/SimModel.h"
#include "Simulation/World/WorldState.h"

class SimulatedPerception
{
public:
  SimulatedPerception(int robot, std::uint64_t seed) : robot(robot), random(seed) {}

  /**
   * Updates the representations for the current frame.
   * @param delayedBall The true ball as it was ballLatency ms ago (position, velocity; world).
   */
  void update(const SimModel& model, const WorldState& state, const SimBallState& delayedBall, RobotPose& robotPose, BallModel& ballModel, ObstacleModel& obstacleModel);

  /** Whether the robot would see a ball at this world position now (range, field of view, occlusion). */
  bool canSee(const SimModel& model, const WorldState& state, const Vector2f& ball) const;

private:
  void updateBall(const SimModel& model, const WorldState& state, const SimBallState& ball, BallModel& ballModel);
  void updateObstacles(const SimModel& model, const WorldState& state, ObstacleModel& obstacleModel);

  int robot;
  SimRandom random;
  bool hasEstimate = false;
  Vector2f estimatePosition = Vector2f::Zero(); /**< The last estimate in the world frame. */
  Vector2f estimateVelocity = Vector2f::Zero();
  unsigned estimateTime = 0;
  int seenFrames = 0; /**< Of the last 10 frames (for seenPercentage). */
  unsigned seenHistory = 0;
};
