/**
 * @file Simulation/Scene/MeshFileImporter.h
 *
 * Reads an external mesh file (OBJ, STL, glTF/GLB, PLY or COLLADA, told by its extension;
 * parsed by Debian's assimp) into one SceneMesh: every triangle mesh of the file with its node
 * transforms applied, polygons triangulated, lines and points dropped, normals taken from
 * the file or computed smooth, texture coordinates of the first channel where every part
 * has them. Coordinates are taken as written (x, y, z), scaled by the given unit; a Y-up
 * file is turned Z-up by a <Rotation> of the appearance, as SimRobot does with its meshes.
 * All file access goes through a SceneSource::FileReader (for external .mtl or .bin files too).
 */

#pragma once

#include "SceneNodes.h"
#include "SceneSource.h"
#include <stdexcept>
#include <string>

namespace MeshFileImporter
{
  /** The formats read, by file extension (case does not matter). */
  constexpr const char* supportedFormats = ".obj, .stl, .ply, .gltf, .glb, .dae";

  /** Whether the file's extension is one of supportedFormats. */
  bool isSupported(const std::string& path);

  /** The largest mesh accepted, against absurd input. */
  constexpr std::size_t maxTriangles = 4'000'000;

  /** What went wrong, in assimp's words or ours (without file:line; the caller adds where the file was named). */
  struct Error : std::runtime_error
  {
    using std::runtime_error::runtime_error;
  };

  /** The file's diffuse colour of its first material, if it has one. */
  struct Result
  {
    SceneMesh mesh;
    bool hasColor = false;
    SceneColor color;
  };

  /** Imports a mesh file; scale converts its units to metres. Throws Error. */
  Result import(const std::string& path, float scale, const SceneSource::FileReader& reader = SceneSource::diskReader());
}
