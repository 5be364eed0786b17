/**
 * @file Learning/Policy/PolicyStatistics.cpp
 *
 * Counting nodes and timing decisions.
 */

#include "PolicyStatistics.h"
#include <algorithm>
#include <ctime>

PolicyStructure policyStructure(const DefenderPolicy& policy)
{
  PolicyStructure structure;
  structure.trees = static_cast<int>(policy.trees.size());
  for(const DefenderPolicyTree& tree : policy.trees)
  {
    // Children follow their parents, so one pass in order gives every node its depth.
    std::vector<int> depth(tree.nodes.size(), 0);
    for(std::size_t i = 0; i < tree.nodes.size(); ++i)
    {
      const DefenderPolicyNode& node = tree.nodes[i];
      ++structure.nodes;
      if(node.feature < 0)
      {
        ++structure.leaves;
        ++structure.leafActions[node.action];
        structure.maxDepth = std::max(structure.maxDepth, depth[i]);
        continue;
      }
      ++structure.featureUses[node.feature];
      depth[node.below] = depth[i] + 1;
      depth[node.above] = depth[i] + 1;
    }
  }
  return structure;
}

PolicyScore scorePolicy(const DefenderPolicy& policy, const std::vector<DefenderSample>& samples, const Vector2f& ownGoal)
{
  PolicyScore score;
  if(samples.empty())
    return score;
  std::vector<DefenderAction::Action> decided(samples.size());
  // The thread's CPU time (a busy machine does not count), repeated for at least 20 ms.
  const auto cpuSeconds = [] {
    timespec now;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + now.tv_nsec * 1e-9;
  };
  long long decisions = 0;
  const double start = cpuSeconds();
  double elapsed = 0.;
  do
  {
    for(std::size_t i = 0; i < samples.size(); ++i)
      decided[i] = policy.decide(samples[i].features, ownGoal);
    decisions += static_cast<long long>(samples.size());
    elapsed = cpuSeconds() - start;
  } while(elapsed < 0.02);
  score.decisionNanoseconds = elapsed * 1e9 / static_cast<double>(decisions);
  for(std::size_t i = 0; i < samples.size(); ++i)
  {
    ++score.total;
    score.correct += decided[i] == samples[i].action;
    ++score.confusion[samples[i].action][decided[i]];
  }
  return score;
}
