/**
 * @file Learning/Policy/PolicyJson.cpp
 */

#include "PolicyJson.h"
#include "Tools/Streams/TypeRegistry.h"

nlohmann::json PolicyJson::structure(const PolicyStructure& structure)
{
  nlohmann::json leafActions = nlohmann::json::object();
  for(int a = 0; a < DefenderAction::numOfActions; ++a)
    leafActions[TypeRegistry::getEnumName(static_cast<DefenderAction::Action>(a))] = structure.leafActions[a];
  return {{"trees", structure.trees}, {"nodes", structure.nodes}, {"leaves", structure.leaves}, {"maxDepth", structure.maxDepth}, {"featureUses", structure.featureUses},
    {"leafActions", leafActions}};
}

nlohmann::json PolicyJson::score(const PolicyScore& score)
{
  nlohmann::json confusion = nlohmann::json::array();
  for(const auto& row : score.confusion)
    confusion.push_back(row);
  return {{"total", score.total}, {"correct", score.correct}, {"accuracy", score.accuracy()}, {"confusion", confusion}, {"decisionNanoseconds", score.decisionNanoseconds}};
}
