/**
 * @file Rendering/GLFunctions.h
 *
 * The OpenGL 3.3 core functions the renderer uses, loaded through OSMesaGetProcAddress (the types
 * of the OpenGL 1.1 ones from their declarations in gl.h, which are never called). Going
 * through the context's own loader (instead of linking libGL or libOpenGL, whose dispatch would
 * silently drop every call into an OSMesa context) makes the renderer independent of the order
 * in which the linker sees the libraries.
 */

#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

/** X-macro list: name, pointer type. */
#define MCSDA_GL_FUNCTIONS(F) \
  F(glActiveTexture, PFNGLACTIVETEXTUREPROC) \
  F(glAttachShader, PFNGLATTACHSHADERPROC) \
  F(glBindBuffer, PFNGLBINDBUFFERPROC) \
  F(glBindFramebuffer, PFNGLBINDFRAMEBUFFERPROC) \
  F(glBindRenderbuffer, PFNGLBINDRENDERBUFFERPROC) \
  F(glBindTexture, decltype(&::glBindTexture)) \
  F(glBindVertexArray, PFNGLBINDVERTEXARRAYPROC) \
  F(glBlendFunc, decltype(&::glBlendFunc)) \
  F(glBlitFramebuffer, PFNGLBLITFRAMEBUFFERPROC) \
  F(glBufferData, PFNGLBUFFERDATAPROC) \
  F(glCheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC) \
  F(glClear, decltype(&::glClear)) \
  F(glClearColor, decltype(&::glClearColor)) \
  F(glCompileShader, PFNGLCOMPILESHADERPROC) \
  F(glCreateProgram, PFNGLCREATEPROGRAMPROC) \
  F(glCreateShader, PFNGLCREATESHADERPROC) \
  F(glCullFace, decltype(&::glCullFace)) \
  F(glDeleteBuffers, PFNGLDELETEBUFFERSPROC) \
  F(glDeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC) \
  F(glDeleteProgram, PFNGLDELETEPROGRAMPROC) \
  F(glDeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC) \
  F(glDeleteShader, PFNGLDELETESHADERPROC) \
  F(glDeleteTextures, decltype(&::glDeleteTextures)) \
  F(glDeleteVertexArrays, PFNGLDELETEVERTEXARRAYSPROC) \
  F(glDepthFunc, decltype(&::glDepthFunc)) \
  F(glDisable, decltype(&::glDisable)) \
  F(glDrawArraysInstanced, PFNGLDRAWARRAYSINSTANCEDPROC) \
  F(glEnable, decltype(&::glEnable)) \
  F(glEnableVertexAttribArray, PFNGLENABLEVERTEXATTRIBARRAYPROC) \
  F(glFinish, decltype(&::glFinish)) \
  F(glFramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC) \
  F(glFrontFace, decltype(&::glFrontFace)) \
  F(glGenBuffers, PFNGLGENBUFFERSPROC) \
  F(glGenerateMipmap, PFNGLGENERATEMIPMAPPROC) \
  F(glGenFramebuffers, PFNGLGENFRAMEBUFFERSPROC) \
  F(glGenRenderbuffers, PFNGLGENRENDERBUFFERSPROC) \
  F(glGenTextures, decltype(&::glGenTextures)) \
  F(glGenVertexArrays, PFNGLGENVERTEXARRAYSPROC) \
  F(glGetError, decltype(&::glGetError)) \
  F(glGetIntegerv, decltype(&::glGetIntegerv)) \
  F(glGetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC) \
  F(glGetProgramiv, PFNGLGETPROGRAMIVPROC) \
  F(glGetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC) \
  F(glGetShaderiv, PFNGLGETSHADERIVPROC) \
  F(glGetString, decltype(&::glGetString)) \
  F(glGetUniformLocation, PFNGLGETUNIFORMLOCATIONPROC) \
  F(glLinkProgram, PFNGLLINKPROGRAMPROC) \
  F(glPixelStorei, decltype(&::glPixelStorei)) \
  F(glReadPixels, decltype(&::glReadPixels)) \
  F(glRenderbufferStorageMultisample, PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC) \
  F(glShaderSource, PFNGLSHADERSOURCEPROC) \
  F(glTexImage2D, decltype(&::glTexImage2D)) \
  F(glTexParameteri, decltype(&::glTexParameteri)) \
  F(glUniform1f, PFNGLUNIFORM1FPROC) \
  F(glUniform1i, PFNGLUNIFORM1IPROC) \
  F(glUniform3fv, PFNGLUNIFORM3FVPROC) \
  F(glUniform4fv, PFNGLUNIFORM4FVPROC) \
  F(glUniformMatrix4fv, PFNGLUNIFORMMATRIX4FVPROC) \
  F(glUseProgram, PFNGLUSEPROGRAMPROC) \
  F(glVertexAttribDivisor, PFNGLVERTEXATTRIBDIVISORPROC) \
  F(glVertexAttribPointer, PFNGLVERTEXATTRIBPOINTERPROC) \
  F(glViewport, decltype(&::glViewport))

/** The loaded functions of one context (valid while it exists). */
struct GLFunctions
{
#define MCSDA_GL_DECLARE(name, type) type name = nullptr;
  MCSDA_GL_FUNCTIONS(MCSDA_GL_DECLARE)
#undef MCSDA_GL_DECLARE

  using Proc = void (*)();

  /** Loads every function with this loader; throws std::runtime_error naming the first one missing. */
  void load(Proc (*getProcAddress)(const char* name));
};
