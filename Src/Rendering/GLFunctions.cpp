/**
 * @file Rendering/GLFunctions.cpp
 */

#include "GLFunctions.h"
#include <stdexcept>
#include <string>

void GLFunctions::load(Proc (*getProcAddress)(const char* name))
{
#define MCSDA_GL_LOAD(name, type) \
  name = reinterpret_cast<type>(getProcAddress(#name)); \
  if(!name) \
    throw std::runtime_error(std::string("the GL context has no function ") + #name);
  MCSDA_GL_FUNCTIONS(MCSDA_GL_LOAD)
#undef MCSDA_GL_LOAD
}
