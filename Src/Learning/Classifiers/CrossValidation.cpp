/**
 * @file Learning/Classifiers/CrossValidation.cpp
 *
 * The folds and the comparison.
 */

#include "CrossValidation.h"
#include "Learning/Classifiers/Classifier.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include "Simulation/World/RandomStreams.h"
#include "Simulation/World/SimRandom.h"
#include <stdexcept>

std::vector<int> stratifiedFolds(const std::vector<DefenderSample>& samples, int folds, std::uint64_t seed)
{
  std::vector<std::vector<std::size_t>> byAction(DefenderAction::numOfActions);
  for(std::size_t i = 0; i < samples.size(); ++i)
    byAction[samples[i].action].push_back(i);
  SimRandom random(streamSeed(seed, RandomStream::crossValidationFolds));
  std::vector<int> fold(samples.size(), 0);
  int next = 0;
  for(std::vector<std::size_t>& indices : byAction)
  {
    // A Fisher-Yates shuffle of our own: std::shuffle's order differs between standard libraries.
    for(std::size_t i = indices.size(); i > 1; --i)
      std::swap(indices[i - 1], indices[random.next() % i]);
    for(const std::size_t index : indices)
    {
      fold[index] = next;
      next = (next + 1) % folds;
    }
  }
  return fold;
}

std::vector<ClassifierScore> compareClassifiers(const std::vector<DefenderSample>& samples, int folds, std::uint64_t seed, const PolicyLearnerSettings& settings)
{
  if(folds < 2 || samples.size() < static_cast<std::size_t>(folds))
    throw std::invalid_argument("cross-validation needs at least 2 folds and a sample per fold");
  const std::vector<int> fold = stratifiedFolds(samples, folds, seed);
  std::vector<ClassifierScore> scores;
  for(const ClassifierKind kind : {ClassifierKind::decisionTree, ClassifierKind::randomForest, ClassifierKind::kNearest, ClassifierKind::mlp})
  {
    PolicyLearnerSettings kindSettings = settings;
    kindSettings.kind = kind;
    std::vector<double> accuracies;
    double seconds = 0.;
    for(int k = 0; k < folds; ++k)
    {
      std::vector<DefenderSample> training, test;
      for(std::size_t i = 0; i < samples.size(); ++i)
        (fold[i] == k ? test : training).push_back(samples[i]);
      const auto start = std::chrono::steady_clock::now();
      const Classifier classifier(training, kindSettings);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::vector<DefenderAction::Action> predicted = classifier.predict(test);
      std::size_t correct = 0;
      for(std::size_t i = 0; i < test.size(); ++i)
        correct += predicted[i] == test[i].action;
      accuracies.push_back(test.empty() ? 0. : static_cast<double>(correct) / test.size());
    }
    ClassifierScore score{kind};
    for(const double accuracy : accuracies)
      score.meanAccuracy += accuracy / folds;
    for(const double accuracy : accuracies)
      score.stdAccuracy += (accuracy - score.meanAccuracy) * (accuracy - score.meanAccuracy) / folds;
    score.stdAccuracy = std::sqrt(score.stdAccuracy);
    score.trainSeconds = seconds / folds;
    scores.push_back(score);
  }
  return scores;
}
