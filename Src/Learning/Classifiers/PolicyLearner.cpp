/**
 * @file Learning/Classifiers/PolicyLearner.cpp
 *
 * The trainer's entry point.
 */

#include "PolicyLearner.h"
#include "Learning/Classifiers/Classifier.h"
#include <algorithm>
#include <stdexcept>

DefenderPolicy learnDefenderPolicy(const std::vector<DefenderSample>& samples, const PolicyLearnerSettings& settings)
{
  if(samples.empty())
    throw std::invalid_argument("no samples to learn a policy from");
  if(!isExportable(settings.kind))
    throw std::invalid_argument("a " + classifierName(settings.kind) + " classifier cannot be exported to a policy (only tree and forest)");
  DefenderPolicy policy = Classifier(samples, settings).exportPolicy();
  nameLearnedPolicy(policy, samples, settings);
  return policy;
}

void nameLearnedPolicy(DefenderPolicy& policy, const std::vector<DefenderSample>& samples, const PolicyLearnerSettings& settings)
{
  std::uint32_t iteration = 0;
  for(const DefenderSample& sample : samples)
    iteration = std::max(iteration, sample.iteration);
  policy.iteration = static_cast<int>(iteration);
  const std::string depth = " (max depth " + std::to_string(settings.maxDepth) + ") from " + std::to_string(samples.size()) + " samples";
  policy.name = settings.kind == ClassifierKind::randomForest ? "random forest of " + std::to_string(policy.trees.size()) + " trees" + depth : "decision tree" + depth;
}
