/**
 * @file Simulation/Scene/SceneLoader.h
 *
 * Builds a SceneModel from a SimRobot scene file: instantiates the <Scene> with its refs
 * (attribute merge, child override), Sets (first wins, instance before macro) and
 * placeholders ($x, $(x), ${x}), parses every value with its unit, and composes the poses.
 * Bad input throws a SceneError "file:line: message"; limits keep absurd input from
 * exhausting time or memory.
 */

#pragma once

#include "SceneModel.h"
#include "SceneSource.h"
#include <string>

namespace SceneLoader
{
  /** The limits of an instantiation. */
  constexpr int maxInstanceDepth = 100; /**< Nesting of instantiated elements. */
  constexpr std::size_t maxInstances = 500000; /**< Instantiated elements in all. */
  constexpr int maxRefChain = 64; /**< Macros in one chain of refs. */
  constexpr std::size_t maxValueLength = 65536; /**< Characters of an attribute value with placeholders replaced. */

  /** Loads a scene file (and its includes, through reader); throws SceneError on bad input. */
  SceneModel load(const std::string& path, const SceneSource::FileReader& reader = SceneSource::diskReader());
}
