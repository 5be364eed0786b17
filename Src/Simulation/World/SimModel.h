/**
 * @file Simulation/World/SimModel.h
 *
 * The immutable description of a simulated match: the field (FieldDimensions of the
 * location), the ball (BallSpecification, mass from the scene), the robots of both teams with
 * their start poses and jersey colours (from the SceneModel), and the parameters of robots,
 * referee, perception and match (the .cfg files in Config/Simulation). Built once, then only read by
 * every step of every WorldState.
 */

#pragma once

#include "Representations/Configuration/BallSpecification.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "SimParameters.h"
#include "Tools/Math/Pose2f.h"
#include <array>
#include <functional>
#include <string>
#include <vector>

class ParameterRules;

class SceneModel;

struct SimModel
{
  struct Robot
  {
    std::string name; /**< The scene's body, e.g. "robot21". */
    int team = 0; /**< 0: defends negative x; 1: defends positive x. */
    int number = 1; /**< The player number within the team, 1-based. */
    Pose2f startPose; /**< World frame, mm. */
    std::string teamColor; /**< From the scene; empty if it sets none. */
  };

  FieldDimensions field;
  BallSpecification ballSpecification;
  float ballRadius = 50.f; /**< mm */
  float ballMass = 44.f; /**< g */
  float ballDeceleration = 350.f; /**< Of a rolling ball, mm/s^2 (positive). */
  SimRobotParameters robot;
  SimRefereeParameters referee;
  SimPerceptionParameters perception;
  SimMatchParameters match;
  int defenderNumber = 2; /**< The player number of each team's defender (DefenderPolicyProvider's, see loadDefenderNumber()). */
  std::vector<Robot> robots; /**< The first team's robots, then the second team's, each by player number. */
  std::array<Vector2f, 4> goalPosts; /**< Centres: own left, own right, opponent left, opponent right (world). */

  /** The robots of a team (0 or 1). */
  int teamSize(int team) const;

  /** The index in robots of a team's player, -1 if there is none. */
  int robotIndex(int team, int number) const;

  /** The pose that maps a team's own field frame (own goal at negative x) to the world frame. */
  static Pose2f teamToWorld(int team) { return team == 0 ? Pose2f() : Pose2f(3.14159265f); }

  /** The field diagonal, mm (the normaliser of the MCSDA reward). */
  float fieldDiagonal() const;

  /**
   * Builds the model. Reads FieldDimensions and BallSpecification of the Default location, the
   * defender's number of the Default scenario (loadDefenderNumber()) and the .cfg files in
   * Config/Simulation below configDirectory; throws ConfigError
   * ("file:line: message") on bad or missing files and std::runtime_error if the scene has no
   * robots or no ball.
   */
  static SimModel build(const SceneModel& scene, const std::string& configDirectory);
};

/**
 * The player number of the team's defender, as DefenderPolicyProvider reads it from
 * defenderPolicyProvider.cfg on the configuration search path of the current Global scope (the one
 * source of the number: DefenderRole in the robots, the statistics and the trainer here); throws
 * ConfigError if the file is missing or malformed or the number is no player number.
 */
int loadDefenderNumber();

/** Reads one Config/Simulation file (e.g. "robot.cfg") into a streamable and checks its ranges with checkRules; throws ConfigError. */
void loadSimParameters(Streamable& parameters, const std::string& configDirectory, const std::string& fileName, const std::function<void(ParameterRules&)>& checkRules);
