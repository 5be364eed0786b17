/**
 * @file Learning/Training/LearnerPolicy.cpp
 */

#include "LearnerPolicy.h"
#include <stdexcept>
#include <string>

void installPolicy(Match& match, int robot, const DefenderPolicy& policy)
{
  if(match.frames() == 0)
    match.step();
  match.robot(robot).process().get<DefenderPolicy>("DefenderPolicy") = policy;
}

void installDefenderPolicy(Match& match, int team, const DefenderPolicy& policy)
{
  const int number = match.model().match.defenderNumber, robot = match.model().robotIndex(team, number);
  if(robot < 0)
    throw std::runtime_error("the scene has no player " + std::to_string(number) + " (the defender) in team " + std::to_string(team + 1));
  installPolicy(match, robot, policy);
}
