/**
 * @file Learning/Training/FullSimulatorRollout.h
 *
 * The full-simulator back-end of the MCSDA rollouts: a copy of the roll-in's WorldState stepped
 * by the match simulator (walk, physics with all robots, referee), its random generator reseeded
 * for each rollout and the ball drawn around the true one with ballPositionNoise /
 * ballVelocityNoise (the learner's estimate is not the truth); every behaviour frame draws each
 * robot's walk noise as SimulatedRobot does. The learner walks as MCSDADefenderCard makes it walk (along the action's field
 * axis at walkSpeed, turning towards the ball, standing for infeasible moves), with its command
 * renewed at every behaviour frame; the other robots keep executing their last commands (their
 * behaviour is not part of a WorldState). Features for the policy's later steps are the true ones.
 */

#pragma once

#include "MCSDAParameters.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "RolloutStart.h"
#include "RolloutTrace.h"
#include "Simulation/World/SimModel.h"
#include "Simulation/World/SimRandom.h"

class FullSimulatorRollout
{
public:
  FullSimulatorRollout(const SimModel& model, const MCSDAParameters& parameters);

  /** One rollout: the summed reward of H steps; the world at its end goes to `end`, its course to `trace` if given. */
  float rollout(const RolloutStart& start, DefenderAction::Action first, const DefenderPolicy& policy, SimRandom& random, WorldState* end = nullptr, RolloutTrace* trace = nullptr) const;

  /** The learner's true features in a world state. */
  static DefenderFeatures features(const WorldState& world, int learner, int team);

private:
  /** Puts the learner's walk for an action into the world's commands. */
  void command(WorldState& world, int learner, int team, DefenderAction::Action action) const;

  const SimModel& model;
  const MCSDAParameters& parameters;
};
