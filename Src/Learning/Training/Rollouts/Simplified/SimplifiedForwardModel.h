/**
 * @file Learning/Training/Rollouts/Simplified/SimplifiedForwardModel.h
 *
 * The rollout back-end `simplified`: the learner and the ball, nothing else simulated in detail
 * (Docs/MCSDA.md); its parameters are Config/Learning/Rollouts/simplified.cfg. In the learner's
 * own field frame:
 * - the ball starts where the learner's estimate would put it (the true ball plus noise of
 *   ballPositionNoise / ballVelocityNoise) and rolls with the ball's deceleration, stopping at
 *   the field lines;
 * - the learner walks along the axis of its action at learnerSpeed, with noise on the speed and
 *   a sideways drift, or stands; infeasible moves stand, as the card does (DefenderMotion);
 * - within interceptionDistance of the ball the learner controls it (the ball stops there);
 * - opponents within opponentReach of the ball walk towards it; one within kickDistance kicks it
 *   with kickProbability per step towards the learner's goal, with noise.
 * A rollout of H steps takes the given first action, then follows the policy on the model's
 * own state; its value is the sum of the rewards (Eq. 2) at the end of each step.
 */

#pragma once

#include "Learning/Training/Rollouts/RolloutBackend.h"
#include "Tools/Math/Angle.h"
#include "Tools/Streams/AutoStreamable.h"
#include <vector>

STREAMABLE(SimplifiedModelParameters,
{,
  (int) stepDuration, /**< Integration step, ms. */
  (float) learnerSpeed, /**< The learner's walk along the field axes, mm/s. */
  (float) learnerSpeedNoise, /**< Relative standard deviation of that speed per rollout step. */
  (float) learnerDriftNoise, /**< Standard deviation of the sideways drift per rollout step, mm. */
  (float) interceptionDistance, /**< The learner this close to the ball controls it (the card clears it), mm. */
  (float) opponentSpeed, /**< Opponents walk towards the ball at this speed, mm/s. */
  (float) opponentReach, /**< Only opponents this close to the ball go for it, mm. */
  (float) kickDistance, /**< An opponent this close to the ball may kick it, mm. */
  (float) kickProbability, /**< ... with this probability per rollout step. */
  (float) kickSpeed, /**< Towards the learner's goal, mm/s. */
  (float) kickSpeedNoise, /**< Relative standard deviation. */
  (Angle) kickDirectionNoise,
});

/** The ranges of Rollouts/simplified.cfg's values (RolloutBackends::readParameters checks them). */
void checkRules(ParameterRules& rules, const SimplifiedModelParameters& parameters);

class SimplifiedForwardModel : public RolloutBackend
{
public:
  struct State
  {
    Vector2f learner = Vector2f::Zero();
    Vector2f ball = Vector2f::Zero();
    Vector2f ballVelocity = Vector2f::Zero();
    std::vector<Vector2f> opponents;
  };

  SimplifiedForwardModel(const RolloutSettings& settings, const SimplifiedModelParameters& parameters);

  /** The model's state for a roll-in state, without noise (in the learner's own frame). */
  State initialState(const RolloutStart& start) const;

  /** One rollout: the summed reward of H steps; the state at its end goes to `end`, its course to `trace` if given. */
  float rollout(const RolloutStart& start, DefenderAction::Action first, const DefenderPolicy& policy, SimRandom& random, State* end, RolloutTrace* trace = nullptr) const;
  float rollout(const RolloutStart& start, DefenderAction::Action first, const DefenderPolicy& policy, SimRandom& random, RolloutTrace* trace = nullptr) const override
  {
    return rollout(start, first, policy, random, nullptr, trace);
  }

  /** Advances the state by one decision period with the learner doing `action`. */
  void step(State& state, DefenderAction::Action action, SimRandom& random) const;

  /** The features of a model state. */
  static DefenderFeatures features(const State& state);

private:
  const RolloutSettings settings;
  const SimModel& model;
  const SimplifiedModelParameters parameters;
  Vector2f ownGoal;
};
