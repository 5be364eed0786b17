/**
 * @file Learning/Policy/PolicyStatistics.h
 *
 * What a DefenderPolicy is made of, and how well and how fast it decides on a dataset.
 */

#pragma once

#include "Learning/Dataset/DefenderDataset.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include <array>
#include <vector>

struct PolicyStructure
{
  int trees = 0;
  int nodes = 0;
  int leaves = 0;
  int maxDepth = 0; /**< Edges from a root to its deepest leaf (a lone leaf: 0). */
  std::array<int, DefenderFeatures::goalLineCount> featureUses = {}; /**< Inner nodes per feature (6 .. 9: the goal-line features). */
  std::array<int, DefenderAction::numOfActions> leafActions = {}; /**< Leaves per action. */
};

struct PolicyScore
{
  int total = 0;
  int correct = 0;
  std::array<std::array<int, DefenderAction::numOfActions>, DefenderAction::numOfActions> confusion = {}; /**< [label][decided] */
  double decisionNanoseconds = 0.; /**< Mean CPU time of one DefenderPolicy::decide(). */

  double accuracy() const { return total ? static_cast<double>(correct) / total : 0.; }
};

/** The structure of a policy that passes DefenderPolicy::check(). */
PolicyStructure policyStructure(const DefenderPolicy& policy);

/** The policy's decisions on the samples against their labels (ownGoal: the own goal's centre, for the goal-line features), and the time they take. */
PolicyScore scorePolicy(const DefenderPolicy& policy, const std::vector<DefenderSample>& samples, const Vector2f& ownGoal);
