/**
 * @file Simulation/World/SimParameters.h
 *
 * The parameters of the simulated world, read from the .cfg files in Config/Simulation with the
 * framework's strict .cfg reading: the robots' walk and kicks (robot.cfg), the referee
 * (referee.cfg), simulated perception and team communication (perception.cfg) and the match
 * schedule (match.cfg). Units are B-Human's: mm, mm/s, ms, radians (degrees with "deg"). The
 * ranges of the values are the checkRules functions at the end (SimParameters.cpp).
 */

#pragma once

#include "Representations/Configuration/KickInfo.h"
#include "Tools/Math/Angle.h"
#include "Tools/Math/Eigen.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/EnumIndexedArray.h"
#include <vector>

class ParameterRules;
struct FieldDimensions;

/** Walk limits as B-Human's 2019-2021 walk, with acceleration limits. */
STREAMABLE(SimWalkParameters,
{,
  (float)(250.f) maxForward, /**< mm/s */
  (float)(200.f) maxBackward, /**< mm/s */
  (float)(200.f) maxSideways, /**< mm/s */
  (Angle)(70_deg) maxTurn, /**< rad/s */
  (float)(600.f) acceleration, /**< Speed change per second along each axis, mm/s^2. */
  (Angle)(240_deg) turnAcceleration, /**< rad/s^2 */
  (float)(2.f) positionGain, /**< walkToPose: speed per distance to the target, 1/s. */
  (float)(3.f) rotationGain, /**< walkToPose: turn speed per angle to the target, 1/s. */
  (float)(0.05f) speedNoise, /**< Relative standard deviation of the walked speed per behaviour frame. */
});

/** One kick of the simulated motion. */
STREAMABLE(SimKick,
{,
  (float)(0.f) minSpeed, /**< Ball speed at power 0, mm/s. */
  (float)(0.f) maxSpeed, /**< Ball speed at power 1, mm/s. */
  (Angle)(0_deg) direction, /**< The direction the ball leaves in, relative to the robot. */
  (Vector2f)(Vector2f(170.f, 50.f)) ballOffset, /**< Where the ball must be relative to the robot, mm. */
  (int)(400) duration, /**< How long the kick takes, ms. */
  (int)(200) contactTime, /**< When the foot meets the ball after the kick started, ms. */
});

STREAMABLE(SimRobotParameters,
{,
  (SimWalkParameters) walk,
  (float)(110.f) radius, /**< The robot's footprint as a circle (robot-ball and robot-robot contacts), mm. */
  (float)(0.4f) ballRestitution, /**< Of the ball bouncing off a robot. */
  (float)(40.f) kickPositionTolerance, /**< How close to the kick pose the robot must be to kick, mm. */
  (Angle)(10_deg) kickAngleTolerance, /**< How well aligned it must be (unless the request allows more). */
  (float)(90.f) kickReach, /**< The foot hits the ball if it is this close to the kick's ball offset, mm. */
  (float)(0.08f) kickSpeedNoise, /**< Relative standard deviation of the kicked ball speed. */
  (Angle)(4_deg) kickDirectionNoise, /**< Standard deviation of the kick direction. */
  (ENUM_INDEXED_ARRAY(SimKick, KickInfo::KickType)) kicks,
  (float)(300.f) fallSpeed, /**< Relative speed of two colliding robots above which one may fall, mm/s. */
  (float)(0.2f) fallProbability, /**< Probability of a fall per such collision. */
  (int)(6000) getUpDuration, /**< ms */
});

STREAMABLE(SimRefereeParameters,
{,
  (int)(600000) halfDuration, /**< Playing time per half, ms. */
  (int)(1000) initialDuration, /**< ms in INITIAL before READY. */
  (int)(45000) readyDuration, /**< ms */
  (int)(5000) setDuration, /**< ms */
  (int)(30000) setPlayDuration, /**< A free kick lasts until the kicking team touches the ball or this long, ms. */
  (float)(750.f) setPlayDistance, /**< Opponents of the kicking team are kept this far from the ball, mm. */
  (int)(10000) kickOffDefenderWait, /**< The defending team stays outside the centre circle this long after a kick-off, ms. */
  (float)(500.f) leavingFieldMargin, /**< A robot this far outside the field lines is penalised for leaving the field, mm. */
  (int)(45000) penaltyDuration, /**< ms */
  (std::vector<Vector2f>) placements, /**< Manual placement in SET by player number (1 first), in the team's own frame, mm. */
});

STREAMABLE(SimPerceptionParameters,
{,
  (bool)(false) oracle, /**< Ground truth everywhere: no noise, no field of view, no latency, no drops. */
  (float)(6000.f) ballMaxDistance, /**< mm */
  (Angle)(28_deg) ballHalfFieldOfView, /**< Around the head's pan angle (the NAO's cameras). */
  (Angle)(119_deg) maxHeadPan, /**< rad */
  (Angle)(240_deg) headPanSpeed, /**< rad/s */
  (float)(10.f) ballNoise, /**< Standard deviation of a seen ball's position at 0 m, mm. */
  (float)(0.03f) ballNoisePerDistance, /**< ... plus this much per mm of distance. */
  (float)(60.f) ballVelocityNoise, /**< Standard deviation of the estimated velocity, mm/s. */
  (int)(60) ballLatency, /**< How old the seen ball is, ms. */
  (float)(20.f) poseNoise, /**< Standard deviation of the robot's own position, mm. */
  (Angle)(2_deg) rotationNoise,
  (float)(3500.f) obstacleMaxDistance, /**< mm */
  (float)(2000.f) obstacleTeamDistance, /**< Closer obstacles are told teammate or opponent, mm. */
  (float)(40.f) obstacleNoise, /**< mm */
  (float)(1.f) noiseTimeConstant, /**< Pose and obstacle errors are correlated over about this long (s), as filtered estimates are. */
  (int)(500) teamMessageInterval, /**< How often each robot sends, ms. */
  (int)(100) teamMessageDelay, /**< ms */
  (float)(0.05f) teamMessageDropRate,
});

STREAMABLE(SimMatchParameters,
{,
  (int)(10) stepDuration, /**< The physics step, ms. */
  (int)(30) behaviorRate, /**< Behaviour frames per second. */
  (int)(500) rewardSamplePeriod, /**< The defenders' reward is sampled this often during play, ms. */
  (int)(1) firstTeamNumber, /**< GameController team numbers. */
  (int)(2) secondTeamNumber,
});

/** The ranges of the files' values, checked when SimModel reads them (ParameterRules.h). */
namespace SimParameterRules
{
  /** The longest time any duration may be: an hour, ms. */
  constexpr int maxDuration = 3600000;

  void check(ParameterRules& rules, const SimRobotParameters& robot);
  /** The placements must lie on the field. */
  void check(ParameterRules& rules, const SimRefereeParameters& referee, const FieldDimensions& field);
  void check(ParameterRules& rules, const SimPerceptionParameters& perception);
  void check(ParameterRules& rules, const SimMatchParameters& match);
}
