/**
 * @file Rendering/VideoEncoder.h
 *
 * Encodes frames into an H.264 MP4 through FFmpeg's libraries (libavcodec with libx264,
 * libavformat, libswscale) on a thread of its own: push() converts each BGR frame straight into a
 * YUV 4:2:0 picture of a small pool (the only copy), and the thread encodes and writes it, so that
 * rendering and encoding run at the same time. The preset, tune, CRF and whether the index comes
 * first are a VideoEncoding. The file is written under a temporary name in the same folder (of the
 * file a link points to) and renamed to the final one by finish(); for a device or a FIFO
 * (OutputFile.h) it is encoded in the system's temporary folder and its bytes copied there by
 * finish(). A writer destroyed without finish() removes its temporaries (so does a signal that ends
 * the process), so no half-written video is ever left under the final name.
 */

#pragma once

#include "VideoEncoding.h"
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <string>
#include <thread>
#include <vector>

struct AVFrame;

class VideoEncoder
{
public:
  /**
   * Opens the temporary file and the encoder; throws std::runtime_error if the folder is not
   * writable, the size is odd, or FFmpeg has no libx264 or refuses the encoding's settings.
   */
  VideoEncoder(const std::string& path, double fps, int width, int height, const VideoEncoding& encoding = {});
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /** Converts a frame (BGR, 8 bit, the size given) into the next picture; waits while all pictures are queued; throws std::runtime_error if encoding failed. */
  void push(const cv::Mat& frame);

  /** Encodes what is queued, completes the file and renames it to the final name (copies it to a device); throws std::runtime_error. */
  void finish();

  /** Drops the video: stops, removes the temporary file. */
  void abandon();

  const std::string& temporaryPath() const { return temporary; }

private:
  struct Codec; /**< FFmpeg's state: the muxer, the encoder, the converter. */

  void encode();
  void stop();
  void moveToTarget();
  void removeTemporaries();

  std::string path;
  std::string temporary;
  std::unique_ptr<Codec> codec;
  std::thread thread;
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<AVFrame*> unused; /**< Pictures push() may fill. */
  std::deque<AVFrame*> queued; /**< Filled pictures, oldest first. */
  std::string failure; /**< Why the encoding thread stopped, "" while it works. */
  long long pushed = 0;
  bool closing = false;
  bool finished = false;
  int registration = -1; /**< Of the temporary with OutputTemporaries */
  static constexpr std::size_t capacity = 6;
};
