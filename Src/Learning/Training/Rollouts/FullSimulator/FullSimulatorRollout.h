/**
 * @file Learning/Training/Rollouts/FullSimulator/FullSimulatorRollout.h
 *
 * The rollout back-end `fullSimulator`: a copy of the roll-in's WorldState stepped by the match
 * simulator (walk, physics with all robots, referee), its random generator reseeded for each
 * rollout and the ball drawn around the true one with ballPositionNoise / ballVelocityNoise (the
 * learner's estimate is not the truth); every behaviour frame draws each robot's walk noise as
 * SimulatedRobot does. The learner walks as MCSDADefenderCard makes it walk (DefenderMotion, with
 * the card's parameters), with its command renewed at every behaviour frame; the other robots keep
 * executing their last commands (their behaviour is not part of a WorldState). Features for the
 * policy's later steps are the true ones. Its parameters: Config/Learning/Rollouts/fullSimulator.cfg.
 */

#pragma once

#include "Learning/Training/Rollouts/RolloutBackend.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Tools/Streams/AutoStreamable.h"

STREAMABLE(FullSimulatorParameters,
{,
  (bool) walkNoise, /**< Whether the robots' walk speeds are drawn with the simulator's noise at every behaviour frame. */
});

/** The ranges of Rollouts/fullSimulator.cfg's values (RolloutBackends::readParameters checks them). */
void checkRules(ParameterRules& rules, const FullSimulatorParameters& parameters);

class FullSimulatorRollout : public RolloutBackend
{
public:
  FullSimulatorRollout(const RolloutSettings& settings, const FullSimulatorParameters& parameters);

  /** One rollout: the summed reward of H steps; the world at its end goes to `end`, its course to `trace` if given. */
  float rollout(const RolloutStart& start, DefenderAction::Action first, const DefenderPolicy& policy, SimRandom& random, WorldState* end, RolloutTrace* trace = nullptr) const;
  float rollout(const RolloutStart& start, DefenderAction::Action first, const DefenderPolicy& policy, SimRandom& random, RolloutTrace* trace = nullptr) const override
  {
    return rollout(start, first, policy, random, nullptr, trace);
  }

  /** The learner's true features in a world state. */
  static DefenderFeatures features(const WorldState& world, int learner, int team);

  /** What MCSDADefenderCard would request for an action, from the learner's true pose and ball (DefenderMotion). */
  MotionRequest request(const WorldState& world, int learner, int team, DefenderAction::Action action) const;

private:
  const RolloutSettings settings;
  const SimModel& model;
  const FullSimulatorParameters parameters;
};
