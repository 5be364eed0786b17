/**
 * @file Simulation/World/WorldState.h
 *
 * The state of a simulated match as a plain value: robots (true poses and velocities, what
 * their motion is doing, fallen and penalised flags), the ball, the game state with score and
 * clock, and the random generator. Copying a WorldState and stepping the copy continues exactly
 * as the original would: Monte Carlo rollouts rely on that. Everything is in the world frame:
 * the first team defends the goal at negative x. Units: mm, mm/s, rad, ms.
 */

#pragma once

#include "Representations/Configuration/KickInfo.h"
#include "SimRandom.h"
#include "Tools/Math/Pose2f.h"
#include <array>
#include <cstdint>

constexpr int maxSimRobots = 14;

/** What the behaviour last asked the motion to do, translated into the world frame. */
struct SimMotionCommand
{
  enum Type : std::uint8_t
  {
    stand,
    walkAtSpeed, /**< speed in mm/s and rad/s, robot frame */
    walkToPose, /**< to target (world), speed ratios in speed */
    walkToBallAndKick, /**< to the kick pose at ball (world) and kick towards direction (world) */
    dribble, /**< push the ball at ball (world) towards direction (world) */
    playDead,
  };
  Type type = stand;
  Pose2f speed;
  Pose2f target;
  Vector2f ball = Vector2f::Zero();
  float direction = 0.f;
  float precision = 0.f; /**< Tolerated direction error, rad (0: the robot parameter). */
  KickInfo::KickType kickType = KickInfo::walkForwardsLeft;
  float kickPower = 1.f;
};

struct SimRobotState
{
  enum Phase : std::uint8_t
  {
    standing,
    walking,
    kicking,
    fallen, /**< lying, then getting up until phaseEnd */
    offField, /**< penalised: not on the field */
  };
  Pose2f pose;
  Pose2f speed; /**< The walked speed in the robot frame, mm/s and rad/s. */
  Vector2f velocity = Vector2f::Zero(); /**< The world velocity of the last step, mm/s. */
  SimMotionCommand command;
  float speedFactor = 1.f; /**< This frame's walk noise. */
  Phase phase = standing;
  unsigned phaseEnd = 0; /**< When a kick or a get-up ends, ms. */
  unsigned kickContact = 0; /**< When the kicking foot reaches the ball, ms; 0: no contact pending. */
  KickInfo::KickType kickType = KickInfo::walkForwardsLeft;
  float kickSpeed = 0.f;
  float kickDirection = 0.f; /**< world, rad */
  unsigned lastKickTimestamp = 0; /**< When the last kick ended. */
  KickInfo::KickType lastKickType = KickInfo::numOfKickTypes;
  std::uint8_t penalty = 0; /**< PENALTY_NONE or the GameController's penalty. */
  unsigned penaltyEnd = 0;
  unsigned timeWhenPenalized = 0;
  float headPan = 0.f; /**< The head's angle, rad; moved towards the HeadMotionRequest. */
  float headPanTarget = 0.f;
};

struct SimBallState
{
  Vector2f position = Vector2f::Zero();
  Vector2f velocity = Vector2f::Zero();
  int lastTouch = -1; /**< The robot that touched it last, -1 none. */
  unsigned lastTouchTime = 0;
  std::array<unsigned, maxSimRobots> lastContact{}; /**< When each robot was last in contact with it, ms + 1 (0: never). */
};

struct SimGameState
{
  std::uint8_t state = 0; /**< STATE_INITIAL ... STATE_FINISHED */
  std::uint8_t setPlay = 0; /**< SET_PLAY_NONE, GOAL_KICK, CORNER_KICK, KICK_IN */
  int kickingTeam = 0; /**< Team index (0, 1) of the kick-off or set play. */
  bool firstHalf = true;
  bool over = false; /**< The second half has finished. */
  std::array<int, 2> score = {0, 0};
  unsigned stateStart = 0; /**< When the state began, ms. */
  unsigned setPlayStart = 0;
  int timeRemaining = 0; /**< Playing time left in the half, ms. */
  bool kickOffOpen = false; /**< In a kick-off: the ball has not been touched yet. */
  int firstKickOffTeam = 0;
};

struct WorldState
{
  unsigned time = 0; /**< Since the start of the match, ms. */
  int robotCount = 0;
  std::array<SimRobotState, maxSimRobots> robots;
  SimBallState ball;
  SimGameState game;
  SimRandom random;
};
