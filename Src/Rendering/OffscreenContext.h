/**
 * @file Rendering/OffscreenContext.h
 *
 * An OpenGL core-profile context (3.3 or newer; Mesa's llvmpipe gives 4.5) rendering into memory
 * with OSMesa: no window system, no display, no GPU. The scene is drawn into a multisampled
 * framebuffer object and resolved, flipped, into the context's BGRA buffer (without
 * multisampling: drawn into that buffer directly, upside down) (OSMesa keeps images
 * bottom-up in memory, so the flip makes its rows top-down); image() converts it into a BGR cv::Mat. llvmpipe's thread count is LP_NUM_THREADS.
 * A context belongs to the thread that created it.
 */

#pragma once

#include "GLFunctions.h"
#include <opencv2/core.hpp>
#include <string>
#include <vector>

class OffscreenContext
{
public:
  /**
   * Creates the context and checks that it really renders (a clear colour read back).
   * @param samples Multisampling (1: none).
   * Throws std::runtime_error with what went wrong.
   */
  OffscreenContext(int width, int height, int samples = 4);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /** Makes the context current (on this thread) and binds the framebuffer to draw into; call before drawing a frame. */
  void beginFrame();

  /** Resolves the frame and returns it top-down in BGR (8 bit, width x height); the Mat stays valid until the next call. */
  cv::Mat& image();

  int width() const { return imageWidth; }
  int height() const { return imageHeight; }
  int samples() const { return sampleCount; }

  /** Whether frames are to be drawn upside down (projection y negated): without multisampling, straight into the buffer. */
  bool flipped() const { return framebuffer == 0; }
  const GLFunctions& gl() const { return functions; }

  /** "OpenGL 4.5 (Core Profile) Mesa ..., llvmpipe (LLVM ...)" */
  std::string description() const;

private:
  void createFramebuffer();

  int imageWidth;
  int imageHeight;
  int sampleCount;
  void* context = nullptr; /**< OSMesaContext */
  std::vector<unsigned char> buffer; /**< BGRA, what OSMesa renders into (the resolved frame, rows top-down). */
  GLFunctions functions;
  unsigned framebuffer = 0, colorBuffer = 0, depthBuffer = 0;
  cv::Mat bgr;
};
