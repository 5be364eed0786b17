/**
 * @file Learning/Policy/PolicyJson.h
 *
 * A policy's structure and its score on a dataset as JSON (for --json of mcsda learn and mcsda
 * policy info; Docs/Schemas).
 */

#pragma once

#include "PolicyStatistics.h"
#include <nlohmann/json.hpp>

namespace PolicyJson
{
  /** trees, nodes, leaves, maxDepth, featureUses and leafActions (by name). */
  nlohmann::json structure(const PolicyStructure& structure);

  /** total, correct, accuracy, confusion ([label][decided]) and decisionNanoseconds. */
  nlohmann::json score(const PolicyScore& score);
}
