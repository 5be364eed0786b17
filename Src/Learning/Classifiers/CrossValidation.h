/**
 * @file Learning/Classifiers/CrossValidation.h
 *
 * Stratified k-fold cross-validation of the classifier kinds on a dataset.
 */

#pragma once

#include "Learning/Classifiers/PolicyLearner.h"
#include <cstdint>
#include <vector>

struct ClassifierScore
{
  ClassifierKind kind;
  double meanAccuracy = 0.; /**< Over the folds, on their held-out samples. */
  double stdAccuracy = 0.; /**< The folds' standard deviation. */
  double trainSeconds = 0.; /**< Mean wall time of one fold's training. */
};

/**
 * The fold (0 .. folds-1) of every sample: the samples of each action shuffled with the seed and
 * dealt to the folds in turn, so every fold has about the same share of each action.
 */
std::vector<int> stratifiedFolds(const std::vector<DefenderSample>& samples, int folds, std::uint64_t seed);

/**
 * Mean and standard deviation of the held-out accuracy of each kind (tree, forest, k-NN, MLP, with
 * otherwise the given settings) over the same stratified folds. Deterministic for the same input.
 * Throws std::invalid_argument if folds < 2 or there are fewer samples than folds.
 */
std::vector<ClassifierScore> compareClassifiers(const std::vector<DefenderSample>& samples, int folds, std::uint64_t seed,
  const PolicyLearnerSettings& settings = PolicyLearnerSettings());
