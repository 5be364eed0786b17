/**
 * @file Rendering/VideoEncoder.cpp
 */

#include "VideoEncoder.h"
#include "Mp4FastStart.h"
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

VideoEncoder::VideoEncoder(const std::string& path, double fps, int width, int height) : path(path)
{
  if(width % 2 || height % 2)
    throw std::runtime_error("the video size must be even for H.264 (" + std::to_string(width) + "x" + std::to_string(height) + ")");
  const std::filesystem::path final(path);
  if(final.extension() != ".mp4")
    throw std::runtime_error(path + ": the video must be an .mp4 file");
  const std::filesystem::path folder = final.has_parent_path() ? final.parent_path() : std::filesystem::path(".");
  if(!std::filesystem::is_directory(folder))
    throw std::runtime_error(path + ": the folder " + folder.string() + " does not exist");
  // The container follows the extension, so the temporary name ends in .mp4 too.
  temporary = (folder / ("." + final.stem().string() + ".partial-" + std::to_string(getpid()) + ".mp4")).string();
  writer.open(temporary, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, cv::Size(width, height), true);
  if(!writer.isOpened())
  {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot write an H.264 MP4 there (is the folder writable, is FFmpeg with libx264 installed?)");
  }
  thread = std::thread([this] { encode(); });
}

VideoEncoder::~VideoEncoder()
{
  if(!finished)
    abandon();
}

void VideoEncoder::push(const cv::Mat& frame)
{
  std::unique_lock<std::mutex> lock(mutex);
  changed.wait(lock, [this] { return queue.size() < capacity; });
  queue.push_back(frame.clone());
  changed.notify_all();
}

void VideoEncoder::encode()
{
  for(;;)
  {
    cv::Mat frame;
    {
      std::unique_lock<std::mutex> lock(mutex);
      changed.wait(lock, [this] { return !queue.empty() || closing; });
      if(queue.empty())
        return;
      frame = std::move(queue.front());
      queue.pop_front();
      changed.notify_all();
    }
    writer.write(frame);
  }
}

void VideoEncoder::stop()
{
  {
    std::lock_guard<std::mutex> lock(mutex);
    closing = true;
    changed.notify_all();
  }
  if(thread.joinable())
    thread.join();
  writer.release();
}

void VideoEncoder::finish()
{
  stop();
  // The index in front, for browsers that play while loading.
  const std::string indexed = temporary + ".faststart.mp4";
  try
  {
    if(Mp4FastStart::rewrite(temporary, indexed))
      std::filesystem::rename(indexed, temporary);
  }
  catch(const std::exception&)
  {
    std::remove(indexed.c_str());
    std::remove(temporary.c_str());
    finished = true;
    throw;
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if(error)
  {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot move the finished video there: " + error.message());
  }
  finished = true;
}

void VideoEncoder::abandon()
{
  {
    std::lock_guard<std::mutex> lock(mutex);
    queue.clear();
  }
  stop();
  std::remove(temporary.c_str());
  finished = true;
}
