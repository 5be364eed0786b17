/**
 * @file Learning/Training/LearnerPolicy.cpp
 */

#include "LearnerPolicy.h"

void installPolicy(Match& match, int robot, const DefenderPolicy& policy)
{
  if(match.frames() == 0)
    match.step();
  match.robot(robot).process().get<DefenderPolicy>("DefenderPolicy") = policy;
}
