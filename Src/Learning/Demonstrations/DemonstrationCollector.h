/**
 * @file Learning/Demonstrations/DemonstrationCollector.h
 *
 * Collects the demonstrations that the learner team's robots make of the opponent (expert)
 * team's defender during a match (the DefenderDemonstrations of their blackboards), and scores
 * the recogniser against the simulator's ground truth: the expert defender's true positions in
 * the same period, fitted and classified with the same heuristic and parameters. One
 * demonstration per period (the first robot that made one); its confusion matrix counts
 * truth (rows) against recognised (columns).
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
   *        model.match.defenderNumber is the expert.
   */
  DemonstrationCollector(Match& match, int learnerTeam);

  /** Call after every Match::step(). */
  void afterStep(const Match& match);

  const std::vector<DefenderSample>& samples() const { return collected; }
  const RecognitionScore& score() const { return recognition; }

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
  std::vector<std::pair<unsigned, Vector2f>> expertTrack; /**< Its true world positions at the behaviour frames. */
  std::vector<DefenderSample> collected;
  RecognitionScore recognition;
};
