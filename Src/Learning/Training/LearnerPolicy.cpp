/**
 * @file Learning/Training/LearnerPolicy.cpp
 */

#include "LearnerPolicy.h"
#include <stdexcept>
#include <string>

DefenderPolicy singleActionPolicy(DefenderAction::Action action, const std::string& name)
{
  DefenderPolicyNode leaf;
  leaf.action = action;
  DefenderPolicyTree tree;
  tree.nodes.push_back(leaf);
  DefenderPolicy policy;
  policy.trees.push_back(tree);
  policy.name = name;
  policy.iteration = 0;
  return policy;
}

void installPolicy(Match& match, int robot, const DefenderPolicy& policy)
{
  if(match.frames() == 0)
    match.step();
  match.robot(robot).process().get<DefenderPolicy>("DefenderPolicy") = policy;
}

void installDefenderPolicy(Match& match, int team, const DefenderPolicy& policy)
{
  const int number = match.model().defenderNumber, robot = match.model().robotIndex(team, number);
  if(robot < 0)
    throw std::runtime_error("the scene has no player " + std::to_string(number) + " (the defender) in team " + std::to_string(team + 1));
  installPolicy(match, robot, policy);
}
