/**
 * @file Rendering/VideoEncoder.h
 *
 * Encodes frames into an H.264 MP4 (OpenCV VideoWriter, fourcc avc1, through FFmpeg's libx264)
 * on a thread of its own, fed through a short queue, so that rendering and encoding run at the
 * same time. The file is written under a temporary name in the same folder (of the file a link
 * points to) and renamed to the final one by finish(); for a device or a FIFO (OutputFile.h) it is
 * encoded in the system's temporary folder and its bytes copied there by finish(). A writer
 * destroyed without finish() removes its temporaries (so does a signal that ends the process), so no
 * half-written video is ever left under the final name. Before the rename the index is moved to the front
 * (Mp4FastStart), so that browsers play the video while it loads. (OpenCV 4.6 passes no codec options to FFmpeg, so
 * x264 runs with its default preset, medium, on all cores.)
 */

#pragma once

#include <condition_variable>
#include <deque>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <thread>

class VideoEncoder
{
public:
  /** Opens the temporary file; throws std::runtime_error if the folder is not writable or there is no H.264 encoder. */
  VideoEncoder(const std::string& path, double fps, int width, int height);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /** Queues a frame (BGR, the size given; copied); waits while the queue is full. */
  void push(const cv::Mat& frame);

  /** Encodes what is queued, closes the file, moves its index to the front and renames it to the final name (copies it to a device); throws std::runtime_error. */
  void finish();

  /** Drops the video: stops, removes the temporary file. */
  void abandon();

  const std::string& temporaryPath() const { return temporary; }

private:
  void encode();
  void stop();
  void moveToTarget();
  void removeTemporaries();

  std::string path;
  std::string temporary;
  cv::VideoWriter writer;
  std::thread thread;
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<cv::Mat> queue;
  bool closing = false;
  bool finished = false;
  int registrations[2] = {-1, -1}; /**< Of the temporary and its fast-start copy with OutputTemporaries */
  static constexpr std::size_t capacity = 6;
  static constexpr const char* fastStartSuffix = ".faststart.mp4";
};
