/**
 * @file Representations/BehaviorControl/DefenderPolicy.cpp
 *
 * Evaluation and checking of the defender's decision forest.
 */

#include "DefenderPolicy.h"
#include <array>
#include <cmath>

DefenderAction::Action DefenderPolicy::decide(const DefenderFeatures& features, const Vector2f& ownGoal) const
{
  const DefenderFeatureVector values = features.goalLineValues(ownGoal);
  std::array<int, DefenderAction::numOfActions> votes = {};
  for(const DefenderPolicyTree& tree : trees)
  {
    const std::vector<DefenderPolicyNode>& nodes = tree.nodes;
    std::size_t index = 0;
    // Children always follow their parent, so the walk ends after at most nodes.size() steps.
    while(index < nodes.size() && nodes[index].feature >= 0 && nodes[index].feature < DefenderFeatures::goalLineCount)
    {
      const DefenderPolicyNode& node = nodes[index];
      const std::size_t next = static_cast<std::size_t>(values[node.feature] < node.threshold ? node.below : node.above);
      if(next <= index)
        break;
      index = next;
    }
    // A leaf's action is counted only if it is one (an unchecked policy may hold any number up to 255).
    if(index < nodes.size() && nodes[index].feature < 0 && nodes[index].action < DefenderAction::numOfActions)
      ++votes[nodes[index].action];
  }
  DefenderAction::Action best = DefenderAction::stand;
  for(int action = 1; action < DefenderAction::numOfActions; ++action)
    if(votes[action] > votes[best])
      best = static_cast<DefenderAction::Action>(action);
  return best;
}

// The one statement of a valid policy, for every reader (PolicyFile, policy info, the trainer's
// checkpoints, the plugin's provider): each node a leaf (feature -1) with an existing action, or
// an inner node with an existing feature, a finite threshold and both children after it and
// inside the tree (so no walk loops).
std::string DefenderPolicy::check() const
{
  if(trees.empty())
    return "the policy has no trees";
  for(std::size_t t = 0; t < trees.size(); ++t)
  {
    const std::vector<DefenderPolicyNode>& nodes = trees[t].nodes;
    if(nodes.empty())
      return "tree " + std::to_string(t) + " has no nodes";
    for(std::size_t i = 0; i < nodes.size(); ++i)
    {
      const DefenderPolicyNode& node = nodes[i];
      const auto where = [&] { return "tree " + std::to_string(t) + " node " + std::to_string(i) + ": "; }; // built only for an error
      if(node.feature == -1)
      {
        if(node.action >= DefenderAction::numOfActions)
          return where() + "action " + std::to_string(static_cast<int>(node.action)) + " does not exist (0 .. " + std::to_string(DefenderAction::numOfActions - 1) + ")";
        continue;
      }
      if(node.feature < 0 || node.feature >= DefenderFeatures::goalLineCount)
        return where() + "feature " + std::to_string(node.feature) + " does not exist (-1 for a leaf, 0 .. " + std::to_string(DefenderFeatures::goalLineCount - 1) + ")";
      if(!std::isfinite(node.threshold))
        return where() + "threshold " + std::to_string(node.threshold) + " must be finite";
      for(const int child : {node.below, node.above})
        if(child <= static_cast<int>(i) || child >= static_cast<int>(nodes.size()))
          return where() + "child " + std::to_string(child) + " must be after the node and inside the tree (" + std::to_string(nodes.size()) + " nodes)";
    }
  }
  return "";
}

bool DefenderPolicy::usesGoalLine() const
{
  for(const DefenderPolicyTree& tree : trees)
    for(const DefenderPolicyNode& node : tree.nodes)
      if(node.feature >= DefenderFeatures::count)
        return true;
  return false;
}
