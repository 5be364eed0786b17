/**
 * @file Learning/Classifiers/Classifier.cpp
 *
 * Training and prediction with OpenCV ml.
 */

#include "Classifier.h"
#include "Learning/Classifiers/TreeExport.h"
#include "Simulation/World/RandomStreams.h"
#include <opencv2/ml.hpp>
#include <cmath>
#include <stdexcept>

struct Classifier::Model
{
  ClassifierKind kind;
  cv::Ptr<cv::ml::StatModel> model;
  cv::Mat mean, scale; /**< Standardisation (k-NN and MLP only): (x - mean) * scale. */
  int neighbours = 5;
  bool goalLineFeatures = false;
  Vector2f ownGoal = Vector2f::Zero();
};

namespace
{
  /** The paper's six features per sample, or all ten with the goal-line features. */
  cv::Mat featureMatrix(const std::vector<DefenderSample>& samples, bool goalLineFeatures, const Vector2f& ownGoal)
  {
    const int columns = goalLineFeatures ? DefenderFeatures::goalLineCount : DefenderFeatures::count;
    cv::Mat matrix(static_cast<int>(samples.size()), columns, CV_32F);
    for(int i = 0; i < matrix.rows; ++i)
    {
      const DefenderFeatureVector values = samples[i].features.goalLineValues(ownGoal);
      for(int j = 0; j < columns; ++j)
        matrix.at<float>(i, j) = values[j];
    }
    return matrix;
  }

  void standardise(cv::Mat& features, const cv::Mat& mean, const cv::Mat& scale)
  {
    for(int i = 0; i < features.rows; ++i)
    {
      cv::Mat row = features.row(i);
      row = (row - mean).mul(scale);
    }
  }

  cv::Ptr<cv::ml::StatModel> train(const cv::Mat& features, const std::vector<DefenderSample>& samples, const PolicyLearnerSettings& settings)
  {
    cv::Mat labels(features.rows, 1, CV_32S);
    for(int i = 0; i < features.rows; ++i)
      labels.at<int>(i) = samples[i].action;
    cv::Mat varType(features.cols + 1, 1, CV_8U, cv::Scalar(cv::ml::VAR_ORDERED));
    varType.at<uchar>(features.cols) = cv::ml::VAR_CATEGORICAL;
    switch(settings.kind)
    {
      case ClassifierKind::decisionTree:
      {
        cv::Ptr<cv::ml::DTrees> tree = cv::ml::DTrees::create();
        tree->setMaxDepth(settings.maxDepth);
        tree->setMinSampleCount(settings.minSampleCount);
        tree->setCVFolds(0); // No pruning: every node that was grown is used by predict() and exported.
        tree->setUseSurrogates(false);
        tree->train(cv::ml::TrainData::create(features, cv::ml::ROW_SAMPLE, labels, cv::noArray(), cv::noArray(), cv::noArray(), varType));
        return tree;
      }
      case ClassifierKind::randomForest:
      {
        cv::Ptr<cv::ml::RTrees> forest = cv::ml::RTrees::create();
        forest->setMaxDepth(settings.maxDepth);
        forest->setMinSampleCount(settings.minSampleCount);
        forest->setActiveVarCount(settings.activeFeatures);
        forest->setUseSurrogates(false);
        forest->setCalculateVarImportance(false);
        forest->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, settings.trees, 0.));
        forest->train(cv::ml::TrainData::create(features, cv::ml::ROW_SAMPLE, labels, cv::noArray(), cv::noArray(), cv::noArray(), varType));
        return forest;
      }
      case ClassifierKind::kNearest:
      {
        cv::Ptr<cv::ml::KNearest> knn = cv::ml::KNearest::create();
        knn->setDefaultK(settings.neighbours);
        knn->setIsClassifier(true);
        knn->train(features, cv::ml::ROW_SAMPLE, labels);
        return knn;
      }
      case ClassifierKind::mlp:
      {
        // Targets +-1 for the symmetric sigmoid; the predicted class is the largest output.
        cv::Mat targets(features.rows, DefenderAction::numOfActions, CV_32F, cv::Scalar(-1.f));
        for(int i = 0; i < features.rows; ++i)
          targets.at<float>(i, samples[i].action) = 1.f;
        cv::Ptr<cv::ml::ANN_MLP> mlp = cv::ml::ANN_MLP::create();
        mlp->setLayerSizes(std::vector<int>{features.cols, settings.hiddenUnits, DefenderAction::numOfActions});
        mlp->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM, 1., 1.);
        mlp->setTrainMethod(cv::ml::ANN_MLP::RPROP);
        mlp->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 300, 1e-4));
        mlp->train(cv::ml::TrainData::create(features, cv::ml::ROW_SAMPLE, targets));
        return mlp;
      }
    }
    throw std::invalid_argument("unknown classifier kind");
  }
}

Classifier::Classifier(const std::vector<DefenderSample>& samples, const PolicyLearnerSettings& settings) : model(std::make_unique<Model>())
{
  if(samples.empty())
    throw std::invalid_argument("no samples to train on");
  model->kind = settings.kind;
  model->neighbours = settings.neighbours;
  model->goalLineFeatures = settings.goalLineFeatures;
  model->ownGoal = settings.ownGoal;
  cv::Mat features = featureMatrix(samples, model->goalLineFeatures, model->ownGoal);
  if(!isExportable(settings.kind))
  {
    cv::Mat deviation;
    cv::reduce(features, model->mean, 0, cv::REDUCE_AVG);
    cv::Mat centred = features.clone();
    standardise(centred, model->mean, cv::Mat::ones(1, features.cols, CV_32F));
    cv::reduce(centred.mul(centred), deviation, 0, cv::REDUCE_AVG);
    model->scale = cv::Mat(1, features.cols, CV_32F);
    for(int j = 0; j < features.cols; ++j)
    {
      const float sd = std::sqrt(deviation.at<float>(j));
      model->scale.at<float>(j) = sd > 1e-6f ? 1.f / sd : 1.f;
    }
    standardise(features, model->mean, model->scale);
  }
  // RTrees draws its bootstrap samples and split features, ANN_MLP its initial weights from the
  // calling thread's cv::theRNG(): seeded here, training depends on nothing but its input.
  cv::theRNG() = cv::RNG(streamSeed(settings.seed, RandomStream::classifier));
  model->model = train(features, samples, settings);
}

Classifier::~Classifier() = default;

std::vector<DefenderAction::Action> Classifier::predict(const std::vector<DefenderSample>& samples) const
{
  std::vector<DefenderAction::Action> actions(samples.size(), DefenderAction::stand);
  if(samples.empty())
    return actions;
  cv::Mat features = featureMatrix(samples, model->goalLineFeatures, model->ownGoal);
  if(!model->mean.empty())
    standardise(features, model->mean, model->scale);
  cv::Mat results;
  if(model->kind == ClassifierKind::kNearest)
    model->model.dynamicCast<cv::ml::KNearest>()->findNearest(features, model->neighbours, results);
  else
    model->model->predict(features, results);
  for(int i = 0; i < features.rows; ++i)
  {
    int action = 0;
    if(model->kind == ClassifierKind::mlp)
    {
      cv::Point best;
      cv::minMaxLoc(results.row(i), nullptr, nullptr, nullptr, &best);
      action = best.x;
    }
    else
      action = static_cast<int>(std::lround(results.at<float>(i)));
    actions[i] = static_cast<DefenderAction::Action>(action);
  }
  return actions;
}

DefenderPolicy Classifier::exportPolicy() const
{
  if(!isExportable(model->kind))
    throw std::invalid_argument("a " + classifierName(model->kind) + " classifier cannot be exported to a policy (only tree and forest)");
  return TreeExport::toPolicy(*model->model.dynamicCast<cv::ml::DTrees>());
}
