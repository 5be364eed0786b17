/**
 * @file Learning/Training/MCSDAParameters.h
 *
 * The parameters of the MCSDA trainer (Algorithm 1 of Riccio, Capobianco, Nardi, RoboCup 2016)
 * and of its simplified forward model, read from Config/Learning/mcsda.cfg with the framework's
 * strict .cfg reading (unknown or missing attributes are file:line errors). Units: mm, mm/s, ms.
 */

#pragma once

#include "Tools/Math/Angle.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/Enum.h"
#include <string>

/** The simplified forward model: the learner and the ball, with noise (Docs/MCSDA.md). */
STREAMABLE(SimplifiedModelParameters,
{,
  (int)(50) stepDuration, /**< Integration step, ms. */
  (float)(200.f) learnerSpeed, /**< The learner's walk along the field axes, mm/s. */
  (float)(0.1f) learnerSpeedNoise, /**< Relative standard deviation of that speed per rollout step. */
  (float)(30.f) learnerDriftNoise, /**< Standard deviation of the sideways drift per rollout step, mm. */
  (float)(350.f) interceptionDistance, /**< The learner this close to the ball controls it (the card clears it), mm. */
  (float)(180.f) opponentSpeed, /**< Opponents walk towards the ball at this speed, mm/s. */
  (float)(1500.f) opponentReach, /**< Only opponents this close to the ball go for it, mm. */
  (float)(250.f) kickDistance, /**< An opponent this close to the ball may kick it, mm. */
  (float)(0.5f) kickProbability, /**< ... with this probability per rollout step. */
  (float)(2000.f) kickSpeed, /**< Towards the learner's goal, mm/s. */
  (float)(0.3f) kickSpeedNoise, /**< Relative standard deviation. */
  (Angle)(15_deg) kickDirectionNoise,
});

STREAMABLE(MCSDAParameters,
{
  ENUM(Backend,
  {,
    simplified, /**< Rollouts in the simplified forward model. */
    fullSimulator, /**< Rollouts in the match simulator, from a copy of the WorldState. */
  }),

  (int)(500) iterations, /**< N */
  (int)(2000) demonstrations, /**< The imitation set D_e: this many of the file's demonstrations, drawn with the seed (0: all). */
  (int)(8) simulations, /**< K: Monte Carlo simulations per action. */
  (int)(3) horizon, /**< H: rollout steps of one decision period each. */
  (int)(10) rollInSteps, /**< T: labelled states per iteration. */
  (int)(500) decisionPeriod, /**< The length of a step, ms (the defender's decision period). */
  (int)(0) actionSubsample, /**< Evaluate this many of the feasible actions, drawn at random (0: all). */
  (Backend)(simplified) backend,
  (int)(120000) maxWarmUp, /**< Each roll-in starts after a random 0..maxWarmUp ms of play (the initial state distribution). */
  (int)(120000) maxRollInTime, /**< A roll-in that has not labelled T states after this much match time gives up, ms. */
  (std::string)("MCSDA") learnerScenario, /**< The learner team (its defender plays MCSDADefenderCard). */
  (std::string)("DirectAttack") opponentScenario, /**< The expert team. */
  (float)(300.f) feasibilityLookahead, /**< A move is feasible if this far along it the learner is still inside ... */
  (float)(0.f) fieldMargin, /**< ... the field lines plus this margin (mm; both as MCSDADefenderCard decides it). */
  (float)(1.f) walkSpeed, /**< Full simulator: the move actions' walk speed ratio, as mcsdaDefenderCard.cfg. */
  (float)(1.5f) turnGain, /**< Full simulator: turn speed ratio per radian off the ball, as mcsdaDefenderCard.cfg. */
  (float)(100.f) ballPositionNoise, /**< Both back-ends: standard deviation of the learner's ball estimate at a rollout's start, mm. */
  (float)(80.f) ballVelocityNoise, /**< ... of its velocity, mm/s. */
  (std::string)("tree") classifier, /**< Retrained every iteration: tree or forest (Docs/MCSDA.md, "Classifiers"). */
  (int)(10) trees, /**< Forest only. */
  (int)(8) maxDepth,
  (int)(10) minSampleCount, /**< A node with fewer samples is not split. */
  (SimplifiedModelParameters) simplifiedModel,
});
