/**
 * @file Tests/Unit/Learning/Classifiers/PolicyLearnerTest.cpp
 *
 * Training and export: the exported trees decide as OpenCV predicts, a learnable problem is
 * learned, training is deterministic (also across OpenCV's thread counts), bad requests throw.
 */

#include "Unit/ConfiguredOwnGoal.h"
#include "Learning/Classifiers/Classifier.h"
#include "Learning/Classifiers/PolicyLearner.h"
#include "Learning/Policy/PolicyFile.h"
#include "Unit/Learning/SyntheticSamples.h"
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <set>
#include <stdexcept>

namespace
{
  PolicyLearnerSettings settings(ClassifierKind kind, int trees = 10)
  {
    PolicyLearnerSettings s;
    s.kind = kind;
    s.trees = trees;
    return s;
  }

  double accuracy(const DefenderPolicy& policy, const std::vector<DefenderSample>& samples)
  {
    std::size_t correct = 0;
    for(const DefenderSample& sample : samples)
      correct += policy.decide(sample.features, shippedOwnGoal()) == sample.action;
    return static_cast<double>(correct) / samples.size();
  }
}

TEST(PolicyLearnerTest, ExportedTreesDecideAsOpenCVPredictsOnHeldOutSamples)
{
  // Noisy labels make the trees of the forest disagree, so its votes tie now and then (even count).
  const std::vector<DefenderSample> training = syntheticSamples(3000, 1, 0.3);
  const std::vector<DefenderSample> heldOut = syntheticSamples(3000, 2, 0.3);
  for(const ClassifierKind kind : {ClassifierKind::decisionTree, ClassifierKind::randomForest})
    for(const int trees : {10, 15})
    {
      const Classifier classifier(training, settings(kind, trees));
      const DefenderPolicy policy = classifier.exportPolicy();
      EXPECT_EQ(policy.check(), "");
      EXPECT_EQ(policy.trees.size(), kind == ClassifierKind::randomForest ? static_cast<std::size_t>(trees) : 1u);
      const std::vector<DefenderAction::Action> predicted = classifier.predict(heldOut);
      int disagree = 0;
      for(std::size_t i = 0; i < heldOut.size(); ++i)
        disagree += policy.decide(heldOut[i].features, shippedOwnGoal()) != predicted[i];
      EXPECT_EQ(disagree, 0) << classifierName(kind) << " of " << trees;
    }
}

TEST(PolicyLearnerTest, LearnsAProblemWithClearRegions)
{
  const std::vector<DefenderSample> training = syntheticSamples(4000, 3);
  const std::vector<DefenderSample> heldOut = syntheticSamples(2000, 4);
  for(const ClassifierKind kind : {ClassifierKind::decisionTree, ClassifierKind::randomForest})
  {
    const DefenderPolicy policy = learnDefenderPolicy(training, settings(kind));
    EXPECT_GT(accuracy(policy, heldOut), 0.95) << classifierName(kind);
  }
  // The defaults are exportable and learn it too.
  EXPECT_GT(accuracy(learnDefenderPolicy(training, PolicyLearnerSettings()), heldOut), 0.95);
}

TEST(PolicyLearnerTest, LeavesKeepTheActionsWhenSomeNeverOccur)
{
  std::vector<DefenderSample> samples = syntheticSamples(1000, 5);
  for(DefenderSample& sample : samples)
    sample.action = sample.features.ball.x() > 0.f ? DefenderAction::moveDown : DefenderAction::moveRight;
  for(const ClassifierKind kind : {ClassifierKind::decisionTree, ClassifierKind::randomForest})
  {
    const DefenderPolicy policy = learnDefenderPolicy(samples, settings(kind));
    std::set<DefenderAction::Action> leaves;
    for(const DefenderPolicyTree& tree : policy.trees)
      for(const DefenderPolicyNode& node : tree.nodes)
        if(node.feature < 0)
          leaves.insert(node.action);
    EXPECT_EQ(leaves, (std::set<DefenderAction::Action>{DefenderAction::moveDown, DefenderAction::moveRight}));
    EXPECT_EQ(accuracy(policy, samples), 1.);
  }
}

TEST(PolicyLearnerTest, IsDeterministicAlsoAcrossThreadCounts)
{
  const std::vector<DefenderSample> samples = syntheticSamples(3000, 6, 0.2);
  const int threads = cv::getNumThreads();
  for(const ClassifierKind kind : {ClassifierKind::decisionTree, ClassifierKind::randomForest})
  {
    cv::setNumThreads(1);
    const std::string one = PolicyFile::text(learnDefenderPolicy(samples, settings(kind)));
    cv::setNumThreads(4);
    const std::string four = PolicyFile::text(learnDefenderPolicy(samples, settings(kind)));
    cv::setNumThreads(threads);
    const std::string again = PolicyFile::text(learnDefenderPolicy(samples, settings(kind)));
    EXPECT_EQ(one, four) << classifierName(kind);
    EXPECT_EQ(one, again) << classifierName(kind);
  }
  // The seed draws the forest's bootstrap samples.
  PolicyLearnerSettings other = settings(ClassifierKind::randomForest);
  other.seed = 2;
  EXPECT_NE(PolicyFile::text(learnDefenderPolicy(samples, settings(ClassifierKind::randomForest))), PolicyFile::text(learnDefenderPolicy(samples, other)));
}

TEST(PolicyLearnerTest, NamesTheKindsAndRejectsBadRequests)
{
  for(const ClassifierKind kind : {ClassifierKind::decisionTree, ClassifierKind::randomForest, ClassifierKind::kNearest, ClassifierKind::mlp})
    EXPECT_EQ(classifierKind(classifierName(kind)), kind);
  EXPECT_THROW(classifierKind("svm"), std::invalid_argument);
  const std::vector<DefenderSample> samples = syntheticSamples(100, 7);
  EXPECT_THROW(learnDefenderPolicy({}, PolicyLearnerSettings()), std::invalid_argument);
  EXPECT_THROW(learnDefenderPolicy(samples, settings(ClassifierKind::kNearest)), std::invalid_argument);
  EXPECT_THROW(learnDefenderPolicy(samples, settings(ClassifierKind::mlp)), std::invalid_argument);
  EXPECT_THROW(Classifier(samples, settings(ClassifierKind::kNearest)).exportPolicy(), std::invalid_argument);
}

TEST(PolicyLearnerTest, NamesThePolicyAfterItsTrainingData)
{
  std::vector<DefenderSample> samples = syntheticSamples(200, 8);
  samples[17].iteration = 12;
  const DefenderPolicy policy = learnDefenderPolicy(samples, settings(ClassifierKind::randomForest, 5));
  EXPECT_EQ(policy.iteration, 12);
  EXPECT_NE(policy.name.find("random forest of 5 trees"), std::string::npos) << policy.name;
  EXPECT_NE(policy.name.find("200 samples"), std::string::npos) << policy.name;
}
