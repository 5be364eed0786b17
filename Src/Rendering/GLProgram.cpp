/**
 * @file Rendering/GLProgram.cpp
 */

#include "GLProgram.h"
#include <stdexcept>

namespace
{
  unsigned compile(const GLFunctions& gl, unsigned kind, const std::string& source, const std::string& what)
  {
    const unsigned shader = gl.glCreateShader(kind);
    const char* text = source.c_str();
    gl.glShaderSource(shader, 1, &text, nullptr);
    gl.glCompileShader(shader);
    GLint compiled = 0;
    gl.glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
    if(!compiled)
    {
      char log[2048] = {0};
      gl.glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
      gl.glDeleteShader(shader);
      throw std::runtime_error(what + (kind == GL_VERTEX_SHADER ? ": the vertex" : ": the fragment") + " shader does not compile: " + log);
    }
    return shader;
  }
}

unsigned GLProgram::link(const GLFunctions& gl, const std::string& vertexSource, const std::string& fragmentSource, const std::string& what)
{
  const unsigned vertex = compile(gl, GL_VERTEX_SHADER, vertexSource, what);
  unsigned fragment = 0;
  try
  {
    fragment = compile(gl, GL_FRAGMENT_SHADER, fragmentSource, what);
  }
  catch(...)
  {
    gl.glDeleteShader(vertex);
    throw;
  }
  const unsigned program = gl.glCreateProgram();
  gl.glAttachShader(program, vertex);
  gl.glAttachShader(program, fragment);
  gl.glLinkProgram(program);
  gl.glDeleteShader(vertex);
  gl.glDeleteShader(fragment);
  GLint linked = 0;
  gl.glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if(!linked)
  {
    char log[2048] = {0};
    gl.glGetProgramInfoLog(program, sizeof(log), nullptr, log);
    gl.glDeleteProgram(program);
    throw std::runtime_error(what + " does not link: " + log);
  }
  return program;
}
