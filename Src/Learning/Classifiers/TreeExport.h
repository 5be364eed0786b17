/**
 * @file Learning/Classifiers/TreeExport.h
 *
 * Turns the trees of an OpenCV decision tree or random forest (cv::ml::DTrees, which RTrees
 * derives from) into the plugin's DefenderPolicy.
 */

#pragma once

#include "Representations/BehaviorControl/DefenderPolicy.h"

namespace cv::ml
{
  class DTrees;
}

namespace TreeExport
{
  /**
   * One DefenderPolicyTree per root, children after their parents. OpenCV sends a sample left if
   * feature <= c (right if the split is inversed); the exported threshold is the next float above
   * c, so that "feature < threshold" is the same test. Leaves take the node's class label.
   */
  DefenderPolicy toPolicy(const cv::ml::DTrees& trees);
}
