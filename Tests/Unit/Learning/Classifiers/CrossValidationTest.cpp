/**
 * @file Tests/Unit/Learning/Classifiers/CrossValidationTest.cpp
 *
 * The stratified folds and the comparison table of the four classifier kinds.
 */

#include "Learning/Classifiers/CrossValidation.h"
#include "Unit/Learning/SyntheticSamples.h"
#include <gtest/gtest.h>
#include <stdexcept>

TEST(CrossValidationTest, FoldsAreStratifiedAndDeterministic)
{
  const std::vector<DefenderSample> samples = syntheticSamples(1000, 11);
  const std::vector<int> folds = stratifiedFolds(samples, 5, 3);
  ASSERT_EQ(folds.size(), samples.size());
  EXPECT_EQ(folds, stratifiedFolds(samples, 5, 3));
  EXPECT_NE(folds, stratifiedFolds(samples, 5, 4));
  std::array<std::array<int, DefenderAction::numOfActions>, 5> counts = {};
  std::array<int, DefenderAction::numOfActions> perAction = {};
  for(std::size_t i = 0; i < samples.size(); ++i)
  {
    ASSERT_GE(folds[i], 0);
    ASSERT_LT(folds[i], 5);
    ++counts[folds[i]][samples[i].action];
    ++perAction[samples[i].action];
  }
  for(int a = 0; a < DefenderAction::numOfActions; ++a)
    for(int k = 0; k < 5; ++k)
      EXPECT_LE(std::abs(counts[k][a] * 5 - perAction[a]), 5) << "fold " << k << " action " << a;
}

TEST(CrossValidationTest, EvaluatesAllFourKindsDeterministically)
{
  const std::vector<DefenderSample> samples = syntheticSamples(800, 12, 0.1);
  const std::vector<ClassifierScore> scores = compareClassifiers(samples, 4, 1);
  ASSERT_EQ(scores.size(), 4u);
  const ClassifierKind kinds[] = {ClassifierKind::decisionTree, ClassifierKind::randomForest, ClassifierKind::kNearest, ClassifierKind::mlp};
  for(std::size_t i = 0; i < scores.size(); ++i)
  {
    EXPECT_EQ(scores[i].kind, kinds[i]);
    EXPECT_GE(scores[i].meanAccuracy, 0.);
    EXPECT_LE(scores[i].meanAccuracy, 1.);
    EXPECT_GE(scores[i].stdAccuracy, 0.);
    EXPECT_LE(scores[i].stdAccuracy, 0.5);
    // Every kind beats always answering the most frequent action (42 %).
    EXPECT_GT(scores[i].meanAccuracy, 0.5) << classifierName(scores[i].kind);
  }
  // Trees find the axis-parallel regions (10 % of the labels are random).
  EXPECT_GT(scores[0].meanAccuracy, 0.85);
  EXPECT_GT(scores[1].meanAccuracy, 0.85);
  const std::vector<ClassifierScore> again = compareClassifiers(samples, 4, 1);
  for(std::size_t i = 0; i < scores.size(); ++i)
  {
    EXPECT_EQ(again[i].meanAccuracy, scores[i].meanAccuracy) << classifierName(scores[i].kind);
    EXPECT_EQ(again[i].stdAccuracy, scores[i].stdAccuracy);
  }
}

TEST(CrossValidationTest, RejectsTooFewFoldsOrSamples)
{
  const std::vector<DefenderSample> samples = syntheticSamples(3, 13);
  EXPECT_THROW(compareClassifiers(samples, 1, 1), std::invalid_argument);
  EXPECT_THROW(compareClassifiers(samples, 4, 1), std::invalid_argument);
}
