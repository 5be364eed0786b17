/**
 * @file Rendering/OffscreenContext.cpp
 */

#include "OffscreenContext.h"
#include <GL/osmesa.h>
#include <malloc.h>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace
{
  GLFunctions::Proc getProcAddress(const char* name)
  {
    return reinterpret_cast<GLFunctions::Proc>(OSMesaGetProcAddress(name));
  }
}

OffscreenContext::OffscreenContext(int width, int height, int samples) : imageWidth(width), imageHeight(height), sampleCount(std::max(1, samples))
{
  if(width <= 0 || height <= 0 || width > 8192 || height > 8192)
    throw std::runtime_error("image size " + std::to_string(width) + "x" + std::to_string(height) + " is not between 1x1 and 8192x8192");
  const int attributes[] = {OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
    OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  context = OSMesaCreateContextAttribs(attributes, nullptr);
  if(!context)
    throw std::runtime_error("OSMesa could not create an OpenGL 3.3 core-profile context (is Mesa's libOSMesa, package libosmesa6, installed?)");
  // llvmpipe allocates and frees its vertex and bin buffers every frame; above glibc's mmap
  // threshold each of them would be mapped and page-faulted in anew (a fixed ~10 ms per frame here).
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  buffer.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  if(!OSMesaMakeCurrent(static_cast<OSMesaContext>(context), buffer.data(), GL_UNSIGNED_BYTE, width, height))
  {
    OSMesaDestroyContext(static_cast<OSMesaContext>(context));
    throw std::runtime_error("OSMesa could not make its context current");
  }
  try
  {
    functions.load(getProcAddress);
    createFramebuffer();
    // Does it render? Clear to a known colour and read it back from the resolved image.
    beginFrame();
    functions.glClearColor(0.2f, 0.4f, 0.6f, 1.f);
    functions.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const cv::Vec3b pixel = image().at<cv::Vec3b>(imageHeight / 2, imageWidth / 2);
    if(std::abs(pixel[0] - 153) > 2 || std::abs(pixel[1] - 102) > 2 || std::abs(pixel[2] - 51) > 2)
      throw std::runtime_error("the OpenGL context does not render (a clear colour did not read back; " + description() +
        "): is libGL or libOpenGL linked before libOSMesa?");
  }
  catch(...)
  {
    OSMesaDestroyContext(static_cast<OSMesaContext>(context));
    throw;
  }
}

OffscreenContext::~OffscreenContext()
{
  if(framebuffer)
  {
    functions.glDeleteFramebuffers(1, &framebuffer);
    functions.glDeleteRenderbuffers(1, &colorBuffer);
    functions.glDeleteRenderbuffers(1, &depthBuffer);
  }
  OSMesaDestroyContext(static_cast<OSMesaContext>(context));
}

void OffscreenContext::createFramebuffer()
{
  GLint maxSamples = 1;
  functions.glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  sampleCount = std::min(sampleCount, std::max(1, static_cast<int>(maxSamples)));
  if(sampleCount == 1)
    return; // drawn straight into the context's buffer, upside down (see beginFrame)
  functions.glGenFramebuffers(1, &framebuffer);
  functions.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  functions.glGenRenderbuffers(1, &colorBuffer);
  functions.glBindRenderbuffer(GL_RENDERBUFFER, colorBuffer);
  functions.glRenderbufferStorageMultisample(GL_RENDERBUFFER, sampleCount > 1 ? sampleCount : 0, GL_RGBA8, imageWidth, imageHeight);
  functions.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorBuffer);
  functions.glGenRenderbuffers(1, &depthBuffer);
  functions.glBindRenderbuffer(GL_RENDERBUFFER, depthBuffer);
  functions.glRenderbufferStorageMultisample(GL_RENDERBUFFER, sampleCount > 1 ? sampleCount : 0, GL_DEPTH_COMPONENT24, imageWidth, imageHeight);
  functions.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthBuffer);
  if(functions.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("the OpenGL context cannot make a " + std::to_string(sampleCount) + "-sample framebuffer of " + std::to_string(imageWidth) + "x" +
      std::to_string(imageHeight));
}

void OffscreenContext::beginFrame()
{
  if(OSMesaGetCurrentContext() != static_cast<OSMesaContext>(context))
    OSMesaMakeCurrent(static_cast<OSMesaContext>(context), buffer.data(), GL_UNSIGNED_BYTE, imageWidth, imageHeight);
  functions.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  functions.glViewport(0, 0, imageWidth, imageHeight);
  // Without multisampling the frame is drawn into the context's buffer directly: flipped (the
  // renderer turns its projection upside down), so front faces are clockwise.
  functions.glFrontFace(framebuffer ? GL_CCW : GL_CW);
}

cv::Mat& OffscreenContext::image()
{
  // Resolve into the context's own buffer (framebuffer 0), upside down: OSMesa keeps it bottom-up
  // in memory, so the rows come out top-down there and only the channels remain to be converted.
  if(framebuffer)
  {
    functions.glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    functions.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    functions.glBlitFramebuffer(0, 0, imageWidth, imageHeight, 0, imageHeight, imageWidth, 0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  functions.glFinish();
  const cv::Mat bgra(imageHeight, imageWidth, CV_8UC4, buffer.data());
  cv::cvtColor(bgra, bgr, cv::COLOR_BGRA2BGR);
  return bgr;
}

std::string OffscreenContext::description() const
{
  const auto text = [&](GLenum name) {
    const GLubyte* value = functions.glGetString(name);
    return value ? std::string(reinterpret_cast<const char*>(value)) : std::string("?");
  };
  return "OpenGL " + text(GL_VERSION) + ", " + text(GL_RENDERER);
}
