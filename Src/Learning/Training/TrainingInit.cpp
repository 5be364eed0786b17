/**
 * @file Learning/Training/TrainingInit.cpp
 */

#include "TrainingInit.h"

std::string TrainingInits::name(TrainingInit init)
{
  return init == TrainingInit::none ? "none" : "imitation";
}

std::vector<std::string> TrainingInits::names()
{
  return {name(TrainingInit::imitation), name(TrainingInit::none)};
}

bool TrainingInits::parse(const std::string& text, TrainingInit& init)
{
  for(const TrainingInit candidate : {TrainingInit::imitation, TrainingInit::none})
    if(text == name(candidate))
    {
      init = candidate;
      return true;
    }
  return false;
}
