/**
 * @file Simulation/Scene/ComplexAppearanceWriter.h
 *
 * Writes a mesh as a plain SimRobot include: a .rsi2 file whose <Simulation> holds one
 * <ComplexAppearance> macro with its <Surface>, <Vertices>, <Normals>, <TexCoords> (if the
 * mesh has them) and <Triangles> (vertex and normal index per corner). Numbers are written
 * in their shortest exact form, so loading the file gives the same mesh bit for bit.
 */

#pragma once

#include "SceneNodes.h"
#include <string>

namespace ComplexAppearanceWriter
{
  /**
   * The .rsi2 text.
   * @param mesh Vertices in the file's units (not yet scaled to metres).
   * @param name The macro name: scenes use it as <ComplexAppearance ref="name"/>.
   * @param unit The unit of the vertices, written as the unit attribute ("m" is left out).
   * @param color The diffuse colour of the Surface.
   * @param source Named in a comment at the top.
   */
  std::string write(const SceneMesh& mesh, const std::string& name, const std::string& unit, const SceneColor& color, const std::string& source);
}
