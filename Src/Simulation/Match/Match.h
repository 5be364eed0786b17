/**
 * @file Simulation/Match/Match.h
 *
 * A headless match: the world (SimModel, WorldState) stepped at the physics period, and every
 * robot's behaviour executed at the behaviour rate from its team's scenario; what the
 * behaviour requests drives the robot in the following steps. Deterministic: the same setup
 * (scene, configuration, scenarios, seed) gives the same match, on any thread.
 */

#pragma once

#include "MatchStatistics.h"
#include "Simulation/Robots/SimulatedRobot.h"
#include "Simulation/Robots/SimulatedTeamCommunication.h"
#include "Simulation/World/ReusingQueue.h"
#include "Simulation/World/SimModel.h"
#include "Simulation/World/WorldState.h"
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

struct MatchSetup
{
  std::string scene; /**< The .ros2 file. */
  std::string configDirectory; /**< Config/ */
  std::array<std::string, 2> scenarios = {"Default", "Default"}; /**< Of the first and the second team. */
  std::uint64_t seed = 1;
  int halfDuration = -1; /**< Playing time per half, ms; -1: referee.cfg's. */
  int kickOffTeam = 0; /**< The team that kicks off the first half. */
  int oracle = -1; /**< 0 or 1 overrides perception.cfg's oracle setting; -1 keeps it. */
  bool startPlaying = false; /**< Begin in PLAYING at the first kick-off, robots placed by the referee (no INITIAL, READY, SET). */
};

class Match
{
public:
  /** Loads the scene and the configuration and builds every robot (SceneError, ConfigError, ModuleGraphError, std::runtime_error). */
  explicit Match(const MatchSetup& setup);

  /** Builds the match on a model that is already loaded. */
  Match(const MatchSetup& setup, const SimModel& model);

  /**
   * One physics step, preceded by a behaviour frame of every robot when one is due.
   * @return Whether the match goes on (false once it is over).
   */
  bool step();

  /** Steps until the match is over. */
  void run();

  bool isOver() const { return world.game.over; }
  const MatchSetup& setup() const { return matchSetup; }
  const SimModel& model() const { return *sharedModel; }
  const WorldState& state() const { return world; }
  const MatchStatistics& statistics() const { return stats; }
  SimulatedRobot& robot(int index) { return *robots[index]; }
  const SimulatedRobot& robot(int index) const { return *robots[index]; }

  /** The events of the last step. */
  const std::vector<SimEvent>& events() const { return stepEvents; }

  /** Whether the next step will begin with a behaviour frame. */
  bool thinksInNextStep() const;

  /** Whether the last step began with a behaviour frame. */
  bool thoughtInLastStep() const { return thought; }

  /** The number of behaviour frames so far. */
  unsigned frames() const { return frameCount; }

  /** Where the time goes, seconds: the robots' phases (SimulatedRobot::Timings) and the world steps. */
  struct Timings
  {
    SimulatedRobot::Timings robots;
    double world = 0.0; /**< Physics, referee, statistics. */
  };

  /**
   * Gives every random generator of the match a new seed drawn from `random` (the world's, the
   * team communication's, every robot's perception, in this order); everything else is kept.
   * Continuations of one snapshot reseeded differently are different futures of the same state.
   */
  void reseed(SimRandom& random);

  /** Measures from now on where the time goes (costs a few clock reads per robot and frame). */
  void enableProfiling();
  const Timings& timings() const { return timing; }

private:
  friend class MatchSnapshot;
  /** A copy of a match: its model shared, everything else copied (MatchSnapshot). */
  Match(const Match& other);
  Match& operator=(const Match&) = delete;

  void init(SimModel model);
  const SimBallState& delayedBall() const;

  MatchSetup matchSetup;
  std::shared_ptr<const SimModel> sharedModel; /**< Shared by a match and its copies, unchanged after init(). */
  WorldState world;
  std::unique_ptr<SimulatedTeamCommunication> communication;
  std::vector<std::unique_ptr<SimulatedRobot>> robots;
  MatchStatistics stats;
  ReusingQueue<std::pair<unsigned, SimBallState>> ballHistory; /**< (time, ball) of the last steps, oldest first */
  std::vector<SimEvent> stepEvents;
  unsigned frameCount = 0;
  bool thought = false;
  bool profiling = false;
  Timings timing;
};
