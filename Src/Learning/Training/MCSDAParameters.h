/**
 * @file Learning/Training/MCSDAParameters.h
 *
 * The parameters of the MCSDA trainer (Algorithm 1 of Riccio, Capobianco, Nardi, RoboCup 2016),
 * read by readMCSDAParameters (MCSDAParametersFile.h) from Config/Learning/mcsda.cfg with the
 * framework's strict .cfg reading (unknown or missing attributes are file:line errors). What the
 * defender itself decides is not repeated there: the decision period is DefenderActionProvider's
 * and the motion MCSDADefenderCard's, read from the learner scenario's files; each rollout
 * back-end has its own file, Config/Learning/Rollouts/<backend>.cfg. Units: mm, mm/s, ms.
 */

#pragma once

#include "DefenderReward.h"
#include "Tools/BehaviorControl/DefenderMotion.h"
#include "Tools/Streams/AutoStreamable.h"
#include <string>

/** The values of rollInStart. */
namespace RollInStarts
{
  constexpr const char* warmUp = "warmUp"; /**< Each roll-in plays its own warm-up (the paper). */
  constexpr const char* snapshotBank = "snapshotBank"; /**< Each roll-in starts from a copy of a snapshot of the bank (SnapshotBank.h). */
}

/** The values of features: the state features the classifier learns on (DefenderFeatures.h). */
namespace FeatureSets
{
  constexpr const char* paper = "paper"; /**< The paper's six. */
  constexpr const char* goalLine = "goalLine"; /**< Also the goal-line features 6 .. 9. */
}

STREAMABLE(MCSDAParameters,
{
  /** From defenderActionProvider.cfg: the length of a step, ms (the defender's decision period). */
  int decisionPeriod = 0;
  /** From the card's mcsdaDefenderCard.cfg (attribute motion): feasibility and walk of the actions. */
  DefenderMotionParameters motion;
  /** The folder of the back-ends' parameter files (Rollouts/ next to mcsda.cfg). */
  std::string rolloutsDirectory,

  (int) iterations, /**< N */
  (int) demonstrations, /**< The imitation set D_e: this many of the file's demonstrations, drawn with the seed (0: all). */
  (int) simulations, /**< K: Monte Carlo simulations per action. */
  (int) horizon, /**< H: rollout steps of one decision period each. */
  (int) rollInSteps, /**< T: labelled states per iteration. */
  (int) actionSubsample, /**< Evaluate this many of the feasible actions, drawn at random (0: all). */
  (std::string) backend, /**< The rollout back-end's name (RolloutBackends::names()). */
  (int) maxWarmUp, /**< Each roll-in starts after a random 0..maxWarmUp ms of play (the initial state distribution). */
  (int) maxRollInTime, /**< A roll-in that has not labelled T states after this much match time gives up, ms. */
  (std::string) rollInStart, /**< warmUp: each roll-in plays its own 0..maxWarmUp ms first (the paper); snapshotBank: it starts from a snapshot of a bank (SnapshotBank.h). */
  (int) bankSize, /**< snapshotBank: the snapshots in the bank. */
  (int) bankMatches, /**< snapshotBank: the matches a fill plays (even: half of them with each kick-off team). */
  (int) bankRefresh, /**< snapshotBank: the bank is filled anew with the current policy every this many iterations. */
  (std::string) learnerScenario, /**< The learner team (its defender plays MCSDADefenderCard). */
  (std::string) opponentScenario, /**< The expert team. */
  (float) ballPositionNoise, /**< Every back-end: standard deviation of the learner's ball estimate at a rollout's start, mm. */
  (float) ballVelocityNoise, /**< ... of its velocity, mm/s. */
  (RewardWeights) reward, /**< The rollouts' reward (DefenderReward.h): the paper's is ballProximity 1, goalSide 0. */
  (std::string) classifier, /**< Retrained every iteration: tree or forest (Docs/MCSDA.md, "Classifiers"). */
  (int) trees, /**< Forest only. */
  (int) maxDepth,
  (int) minSampleCount, /**< A node with fewer samples is not split. */
  (std::string) features, /**< paper or goalLine (FeatureSets). */
});
