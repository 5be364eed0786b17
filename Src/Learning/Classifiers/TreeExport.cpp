/**
 * @file Learning/Classifiers/TreeExport.cpp
 *
 * The walk over OpenCV's node and split arrays.
 */

#include "TreeExport.h"
#include <opencv2/ml.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace
{
  struct Walk
  {
    const std::vector<cv::ml::DTrees::Node>& nodes;
    const std::vector<cv::ml::DTrees::Split>& splits;
    std::vector<DefenderPolicyNode> out;

    /** Appends the subtree of an OpenCV node (preorder) and returns the index of its root. */
    int emit(int index)
    {
      const cv::ml::DTrees::Node& node = nodes.at(index);
      const int self = static_cast<int>(out.size());
      out.emplace_back();
      if(node.split < 0)
      {
        const int label = static_cast<int>(std::lround(node.value));
        if(label < 0 || label >= DefenderAction::numOfActions)
          throw std::invalid_argument("a leaf's class " + std::to_string(label) + " is no action");
        out[self].action = static_cast<DefenderAction::Action>(label);
        return self;
      }
      // Only ordered splits: Classifier declares every feature VAR_ORDERED.
      const cv::ml::DTrees::Split& split = splits.at(node.split);
      const int left = emit(node.left);
      const int right = emit(node.right);
      DefenderPolicyNode& inner = out[self];
      inner.feature = split.varIdx;
      inner.threshold = std::nextafter(split.c, std::numeric_limits<float>::infinity());
      inner.below = split.inversed ? right : left;
      inner.above = split.inversed ? left : right;
      return self;
    }
  };
}

DefenderPolicy TreeExport::toPolicy(const cv::ml::DTrees& trees)
{
  DefenderPolicy policy;
  for(const int root : trees.getRoots())
  {
    Walk walk{trees.getNodes(), trees.getSplits(), {}};
    walk.emit(root);
    policy.trees.emplace_back();
    policy.trees.back().nodes = std::move(walk.out);
  }
  return policy;
}
