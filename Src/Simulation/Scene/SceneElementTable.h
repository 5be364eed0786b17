/**
 * @file Simulation/Scene/SceneElementTable.h
 *
 * What the loader knows about every element of the SimRobot scene format: its class (for the
 * child override rule and for placement), its attributes, which of them are required, which
 * only another physics engine reads, which child classes it may hold and whether it has text.
 */

#pragma once

#include <string_view>
#include <vector>

/** The classes of elements; an instance's child of a non-repeatable class overrides the macro's. */
enum class SceneElementClass
{
  simulation,
  include,
  scene,
  set,
  light,
  compound,
  body,
  joint,
  translation,
  rotation,
  axis,
  deflection,
  motor,
  mass,
  geometry,
  material,
  friction,
  appearance,
  surface,
  vertices,
  normals,
  texCoords,
  triangles,
  quads,
  sensor,
};

/** The description of one element type. */
struct SceneElementType
{
  const char* name;
  SceneElementClass elementClass;
  std::vector<const char*> attributes; /**< Everything this project reads, "name" and "ref" included where allowed. */
  std::vector<const char*> required;
  std::vector<const char*> engineOnly; /**< Read only by another physics engine: skipped with a warning. */
  std::vector<SceneElementClass> children;
  bool text = false; /**< Whether the element holds a number list. */
};

namespace SceneElementTable
{
  /** The type of an element name, nullptr for an unknown one. */
  const SceneElementType* find(std::string_view name);

  /** Whether several children of this class accumulate (else an instance's child overrides the macro's). */
  bool isRepeatable(SceneElementClass elementClass);

  bool hasAttribute(const SceneElementType& type, std::string_view attribute);
  bool isEngineOnly(const SceneElementType& type, std::string_view attribute);
  bool allowsChild(const SceneElementType& parent, const SceneElementType& child);
}
