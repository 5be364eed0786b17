/**
 * @file Learning/Training/MCSDATrainer.h
 *
 * Monte Carlo Search with Data Aggregation, Algorithm 1 of Riccio, Capobianco, Nardi (RoboCup
 * 2016): the imitation policy is trained on the demonstrations (iteration 0); then each
 * iteration i rolls in with the current policy (RollIn: T states), evaluates every feasible
 * action in each state by K rollouts of horizon H (RolloutEvaluator), labels each state with the
 * best action, aggregates the labels into the dataset and retrains the policy on all of it.
 * Without initialisation (TrainingInit::none) iteration 0 is a policy that always stands and the
 * dataset starts empty; the iterations are the same.
 * Deterministic: every random number derives from (seed, iteration), so the state after an
 * iteration is its checkpoint, and a resumed training continues exactly as an uninterrupted one.
 */

#pragma once

#include "Learning/Classifiers/PolicyLearner.h"
#include "MCSDAParameters.h"
#include "RollIn.h"
#include "RolloutEvaluator.h"
#include "SnapshotBank.h"
#include "TrainerCheckpoint.h"
#include "TrainingInit.h"
#include <future>
#include <memory>

class MCSDATrainer
{
public:
  /**
   * @param threads Rollouts run on this many threads (the result does not depend on it).
   * @param init What iteration 0 is.
   */
  MCSDATrainer(const SimModel& model, const std::string& configDirectory, const MCSDAParameters& parameters, std::uint64_t seed, int threads,
    TrainingInit init = TrainingInit::imitation);

  /**
   * Iteration 0: the imitation policy learned from the demonstrations, or without initialisation
   * the standing policy and an empty dataset. Throws std::invalid_argument for no demonstrations
   * to imitate, or for demonstrations given to a non-initialised training.
   */
  void start(const std::vector<DefenderSample>& demonstrations = {});

  /**
   * Goes on from a checkpoint made from these demonstrations (named so in errors; none without
   * initialisation). Throws std::runtime_error for a checkpoint of the other initialisation
   * (initMismatch), else naming each value (TrainingDescription) that differs, and the seed. The
   * iteration count may differ: a finished training goes on to more iterations.
   */
  void resume(const TrainerCheckpoint& checkpoint, const std::vector<DefenderSample>& demonstrations, const std::string& demonstrationsName);

  /** "" if the checkpoint is of a training with this initialisation, else a message naming both. */
  static std::string initMismatch(const TrainerCheckpoint& checkpoint, TrainingInit init);

  /** Iteration 0 without initialisation: a single leaf, stand (what a robot without a learned behaviour does). */
  static DefenderPolicy standingPolicy();

  /** Where an iteration's roll-in is recorded: a match log with the Monte Carlo search of every labelled state. */
  struct RollInLog
  {
    std::string path;
    std::string scene; /**< The scene file the model was built from (for the log's header, so that it can be rendered). */
    std::string created; /**< Free text for the log's header. */
  };

  /**
   * One iteration of Algorithm 1. With a log, its roll-in is recorded there with the searches
   * (the training goes on exactly as without); a log that cannot be written throws
   * std::runtime_error and leaves the iteration undone.
   */
  void iterate(const RollInLog* log = nullptr);

  int iteration() const { return state.iteration; }
  const DefenderPolicy& policy() const { return state.policy; }
  const std::vector<DefenderSample>& dataset() const { return state.dataset; }
  const TrainerCheckpoint& checkpoint() const { return state; }

  /** Labelled states of the last iteration (with their action values). */
  const std::vector<RolloutStart>& lastStates() const { return states; }
  const std::vector<ActionValues>& lastValues() const { return values; }

  /** Where the time of the iterations so far went, seconds (wall clock). */
  struct Timings
  {
    double rollIn = 0.0;
    double rollouts = 0.0;
    double retraining = 0.0;
  };
  const Timings& timings() const { return timing; }

  /** The imitation set D_e: count of the demonstrations drawn with the seed, in file order (all if count <= 0 or there are not more). */
  static std::vector<DefenderSample> imitationSet(const std::vector<DefenderSample>& demonstrations, int count, std::uint64_t seed);

  TrainingInit init() const { return initialisation; }

  /** What a training from these demonstrations (ignored without initialisation) depends on (TrainingDescription). */
  std::string description(const std::vector<DefenderSample>& demonstrations) const;

  /** The classifier settings of the parameters. Throws std::invalid_argument for a classifier that is not exportable. */
  static PolicyLearnerSettings learnerSettings(const MCSDAParameters& parameters, std::uint64_t seed, const Vector2f& ownGoal);

private:
  void retrain();

  /** The policy after iteration k <= iteration(), learned again from the dataset's samples of iterations 0..k (as retrain() learned it then). */
  DefenderPolicy policyOfIteration(int k) const;

  /** The match an iteration's roll-in plays: from the bank of snapshots (filled first if due), or a new one to warm up. */
  std::unique_ptr<Match> rollInMatch(int iteration);

  bool fromBank() const { return parameters.rollInStart == RollInStarts::snapshotBank; }

  const SimModel& model;
  MCSDAParameters parameters;
  TrainingInit initialisation;
  PolicyLearnerSettings learner;
  RollIn rollIn;
  RolloutEvaluator evaluator;
  int threads;
  SnapshotBank bank;
  TrainerCheckpoint state;
  std::vector<RolloutStart> states;
  std::vector<ActionValues> values;
  Timings timing;
  std::future<std::unique_ptr<Match>> nextMatch; /**< The next iteration's roll-in match, being built. */
  int nextMatchIteration = -1;
};
