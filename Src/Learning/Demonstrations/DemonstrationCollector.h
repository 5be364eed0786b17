/**
 * @file Learning/Demonstrations/DemonstrationCollector.h
 *
 * Collects the demonstrations that the learner team's robots make of the opponent (expert)
 * team's defender during a match (the DefenderDemonstrations of their blackboards), and scores
 * the recogniser against the simulator's ground truth: the expert defender's true positions in
 * the same period, fitted and classified with the same heuristic and parameters. One
 * demonstration per period (the candidate nearest to the expert's goal); its confusion matrix
 * counts truth (rows) against recognised (columns). It also counts the periods in which the
 * expert was within a learner robot's obstacle range, so that the recogniser's coverage
 * (demonstrations per such period) is known next to its accuracy.
 */

#pragma once

#include "Learning/Dataset/DefenderDataset.h"
#include "Representations/BehaviorControl/DefenderDemonstrations.h"
#include "Simulation/Match/Match.h"
#include <array>
#include <map>
#include <vector>

struct RecognitionScore
{
  std::array<std::array<int, DefenderAction::numOfActions>, DefenderAction::numOfActions> confusion{}; /**< [truth][recognised] */
  int misidentified = 0; /**< Demonstrations of a robot other than the expert defender. */
  /** The misidentified demonstrations by the true robot nearest to their start position: [0] a learner robot, [n] the expert team's player n (1-5; the expert's own number when it was the nearest all the same). */
  std::array<int, 6> misidentifiedAs{};
  int periodsPlaying = 0; /**< Decision periods (of the collector's clock) in PLAYING. */
  int periodsInRange = 0; /**< Of these, the periods in which the expert was within a learner robot's obstacle range at some frame. */

  int total() const;
  int correct() const;
  double accuracy() const { return total() ? static_cast<double>(correct()) / total() : 0.0; }
  void add(const RecognitionScore& other);
};

class DemonstrationCollector
{
public:
  /**
   * @param learnerTeam The team whose robots observe (0 or 1); the other team's player
   *        model.defenderNumber is the expert.
   */
  DemonstrationCollector(Match& match, int learnerTeam);

  /** Call after every Match::step(). */
  void afterStep(const Match& match);

  const std::vector<DefenderSample>& samples() const { return collected; }
  const RecognitionScore& score() const { return recognition; }

  /** The expert's true velocity in its own frame (mm/s): the least-squares slope of its world positions in a period. */
  static Vector2f truthVelocity(const std::vector<unsigned>& times, const std::vector<Vector2f>& worldPositions, int expertTeam);

  /** The action the ground truth gives for the expert's true positions (world frame) in a period. */
  static DefenderAction::Action truth(const std::vector<unsigned>& times, const std::vector<Vector2f>& worldPositions, int expertTeam, float standSpeed,
    const std::vector<DefenderAction::Action>& actionMapping);

private:
  int learnerTeam;
  int expert = -1; /**< Robot index of the expert defender. */
  float standSpeed = 60.f;
  std::vector<DefenderAction::Action> actionMapping;
  std::vector<const DefenderDemonstrations*> observers; /**< The learner robots' demonstrations (in their blackboards). */
  std::vector<unsigned> counts; /**< Per observer: demonstrations seen so far. */
  std::map<unsigned, bool> periodsTaken; /**< Period start -> already collected. */
  int decisionPeriod = 0; /**< DefenderActionProvider's, read in the constructor. */
  float obstacleRange = 3500.f; /**< The range of the learner robots' ObstacleModel (mm); unlimited with the oracle. */
  int currentPeriod = -1; /**< The collector's period (time / decisionPeriod) counted last. */
  bool currentInRange = false;
  std::vector<std::pair<unsigned, Vector2f>> expertTrack; /**< Its true world positions at the behaviour frames. */
  std::vector<std::vector<Vector2f>> robotTrack; /**< All robots' true world positions at the same frames (robotTrack[k][robot]; off the field: NaN). */
  std::vector<DefenderSample> collected;
  RecognitionScore recognition;
};
