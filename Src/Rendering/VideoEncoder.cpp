/**
 * @file Rendering/VideoEncoder.cpp
 */

#include "VideoEncoder.h"
#include "Mp4FastStart.h"
#include "Platform/OutputFile.h"
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>
#include <vector>

namespace
{
  /** Where the encoder writes: beside a file it replaces, in the temporary folder for a device or a FIFO. */
  std::string temporaryFor(const std::string& path, const OutputTarget::Target& target)
  {
    // The container follows the extension, so the temporary name ends in .mp4 too.
    const std::string suffix = ".partial-" + std::to_string(getpid()) + ".mp4";
    if(target.kind == OutputTarget::direct)
      return (std::filesystem::temp_directory_path() / ("mcsdaVideo" + suffix)).string();
    const std::filesystem::path final(target.path);
    const std::filesystem::path folder = final.has_parent_path() ? final.parent_path() : std::filesystem::path(".");
    if(!std::filesystem::is_directory(folder))
      throw std::runtime_error(path + ": the folder " + folder.string() + " does not exist");
    return (folder / ("." + final.stem().string() + suffix)).string();
  }
}

VideoEncoder::VideoEncoder(const std::string& path, double fps, int width, int height) : path(path)
{
  if(width % 2 || height % 2)
    throw std::runtime_error("the video size must be even for H.264 (" + std::to_string(width) + "x" + std::to_string(height) + ")");
  const OutputTarget::Target target = OutputTarget::resolve(path);
  if(target.kind == OutputTarget::replaced && std::filesystem::path(path).extension() != ".mp4")
    throw std::runtime_error(path + ": the video must be an .mp4 file");
  temporary = temporaryFor(path, target);
  registrations[0] = OutputTemporaries::add(temporary);
  registrations[1] = OutputTemporaries::add(temporary + fastStartSuffix);
  writer.open(temporary, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, cv::Size(width, height), true);
  if(!writer.isOpened())
  {
    removeTemporaries();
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
  try
  {
    // The index in front, for browsers that play while loading.
    const std::string indexed = temporary + fastStartSuffix;
    if(Mp4FastStart::rewrite(temporary, indexed))
      std::filesystem::rename(indexed, temporary);
    moveToTarget();
  }
  catch(const std::exception&)
  {
    removeTemporaries();
    finished = true;
    throw;
  }
  removeTemporaries();
  finished = true;
}

void VideoEncoder::moveToTarget()
{
  if(OutputTarget::resolve(path).kind == OutputTarget::direct)
  {
    std::ifstream in(temporary, std::ios::binary);
    OutputFile out(path);
    std::vector<char> buffer(1 << 20);
    while(in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0)
      out.write(buffer.data(), static_cast<std::size_t>(in.gcount()));
    if(in.bad())
      throw std::runtime_error(temporary + ": cannot read the encoded video");
    out.commit();
    return;
  }
  std::error_code error;
  std::filesystem::rename(temporary, OutputTarget::resolve(path).path, error);
  if(error)
    throw std::runtime_error(path + ": cannot move the finished video there: " + error.message());
}

void VideoEncoder::removeTemporaries()
{
  std::remove((temporary + fastStartSuffix).c_str());
  std::remove(temporary.c_str());
  for(int& registration : registrations)
  {
    OutputTemporaries::forget(registration);
    registration = -1;
  }
}

void VideoEncoder::abandon()
{
  {
    std::lock_guard<std::mutex> lock(mutex);
    queue.clear();
  }
  stop();
  removeTemporaries();
  finished = true;
}
