/**
 * @file Learning/Classifiers/Classifier.h
 *
 * One trained OpenCV ml classifier of any ClassifierKind over the DefenderFeatures. k-NN and the
 * MLP see standardised features (the training samples' mean and standard deviation); trees and
 * forests see them as they are, so their thresholds export unchanged.
 */

#pragma once

#include "Learning/Classifiers/PolicyLearner.h"
#include <memory>
#include <vector>

class Classifier
{
public:
  /** Trains on the samples. Throws std::invalid_argument for no samples. */
  Classifier(const std::vector<DefenderSample>& samples, const PolicyLearnerSettings& settings);
  ~Classifier();

  /** OpenCV's prediction for each sample's features. */
  std::vector<DefenderAction::Action> predict(const std::vector<DefenderSample>& samples) const;

  /** The trees of a decision tree or forest as the plugin's policy. Throws std::invalid_argument for other kinds. */
  DefenderPolicy exportPolicy() const;

private:
  struct Model;
  std::unique_ptr<Model> model;
};
