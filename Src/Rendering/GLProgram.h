/**
 * @file Rendering/GLProgram.h
 *
 * A GLSL program from the sources of its vertex and fragment shader, compiled and linked in the
 * current context.
 */

#pragma once

#include "GLFunctions.h"
#include <string>

namespace GLProgram
{
  /** The linked program's name; throws std::runtime_error with what (e.g. "the scene shader") and the compiler's or linker's log. */
  unsigned link(const GLFunctions& gl, const std::string& vertexSource, const std::string& fragmentSource, const std::string& what);
}
