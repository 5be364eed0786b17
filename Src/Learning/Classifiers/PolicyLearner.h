/**
 * @file Learning/Classifiers/PolicyLearner.h
 *
 * Trains a classifier (OpenCV ml) on defender samples and exports the exportable ones (decision
 * tree, random forest) to the plugin's DefenderPolicy.
 */

#pragma once

#include "Learning/Classifiers/ClassifierKind.h"
#include "Learning/Dataset/DefenderDataset.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include <cstdint>
#include <string>
#include <vector>

struct PolicyLearnerSettings
{
  ClassifierKind kind = ClassifierKind::decisionTree; /**< See Docs/MCSDA.md, "Classifiers", for the evidence. */
  int trees = 10; /**< Forest only. */
  int maxDepth = 8;
  int minSampleCount = 10; /**< A node with fewer samples is not split. */
  int activeFeatures = 0; /**< Forest: features tried per split; 0: the square root of their number. */
  int neighbours = 5; /**< k-NN only. */
  int hiddenUnits = 32; /**< MLP only: the size of its one hidden layer. */
  bool goalLineFeatures = false; /**< Also the goal-line features 6 .. 9 (DefenderFeatures::goalLineValues), not only the paper's six. */
  Vector2f ownGoal = Vector2f::Zero(); /**< With goalLineFeatures: the own goal's centre (field frame). */
  std::uint64_t seed = 1;
};

/**
 * Trains the (exportable) classifier on the samples and exports it to the plugin's format.
 * Deterministic for the same samples and settings. Throws std::invalid_argument for no samples or
 * a non-exportable kind.
 */
DefenderPolicy learnDefenderPolicy(const std::vector<DefenderSample>& samples, const PolicyLearnerSettings& settings);

/** Sets name (the kind, size and sample count) and iteration (the samples' latest) of a learned policy. */
void nameLearnedPolicy(DefenderPolicy& policy, const std::vector<DefenderSample>& samples, const PolicyLearnerSettings& settings);
