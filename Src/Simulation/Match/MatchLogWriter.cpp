/**
 * @file Simulation/Match/MatchLogWriter.cpp
 */

#include "MatchLogWriter.h"
#include "MatchLogCrc.h"
#include "MatchLogPayload.h"
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <unistd.h>

MatchLogWriter::MatchLogWriter(const std::string& path, const MatchLogHeader& header) : finalPath(path), temporaryPath(path + ".part"), robots(header.robots.size())
{
  buffer.reserve(MatchLogFormat::flushSize * 2);
  buffer.insert(buffer.end(), MatchLogFormat::magic, MatchLogFormat::magic + MatchLogFormat::magicSize);
  for(int i = 0; i < 4; ++i)
    buffer.push_back(static_cast<unsigned char>(MatchLogFormat::version >> (8 * i)));
  append(MatchLogFormat::headerRecord, header);

  fd = ::open(temporaryPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if(fd < 0)
    throw std::runtime_error(temporaryPath + ": cannot create (" + std::strerror(errno) + ")");
  try
  {
    flush(); // So that a file that cannot be written fails now rather than later.
  }
  catch(...)
  {
    ::close(fd);
    ::unlink(temporaryPath.c_str());
    throw;
  }
}

MatchLogWriter::~MatchLogWriter()
{
  if(fd >= 0)
    ::close(fd);
  if(!isClosed)
    ::unlink(temporaryPath.c_str());
}

void MatchLogWriter::write(const MatchLogFrame& frame)
{
  checkWritable();
  if(frame.robots.size() != robots)
    throw std::invalid_argument(finalPath + ": a frame with " + std::to_string(frame.robots.size()) + " robots, the header names " + std::to_string(robots));
  if(frameCount == std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument(finalPath + ": too many frames");
  append(MatchLogFormat::frameRecord, frame);
  ++frameCount;
  if(buffer.size() >= MatchLogFormat::flushSize)
    flush();
}

void MatchLogWriter::write(const MatchLogEvent& event)
{
  checkWritable();
  if(eventCount == std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument(finalPath + ": too many events");
  append(MatchLogFormat::eventRecord, event);
  ++eventCount;
  if(buffer.size() >= MatchLogFormat::flushSize)
    flush();
}

void MatchLogWriter::write(const MatchLogSearch& search)
{
  checkWritable();
  if(search.robot >= robots)
    throw std::invalid_argument(finalPath + ": a search of robot index " + std::to_string(search.robot) + ", the header names " + std::to_string(robots) + " robots");
  append(MatchLogFormat::searchRecord, search);
  ++searchCount;
  if(buffer.size() >= MatchLogFormat::flushSize)
    flush();
}

void MatchLogWriter::close(std::uint32_t time, const std::uint8_t score[2])
{
  checkWritable();
  MatchLogEnd end;
  end.frames = frameCount;
  end.events = eventCount;
  end.time = time;
  end.score[0] = score[0];
  end.score[1] = score[1];
  append(MatchLogFormat::endRecord, end);
  flush();
  if(::fsync(fd) != 0)
    fail(temporaryPath, "cannot sync");
  const int closing = fd;
  fd = -1;
  if(::close(closing) != 0)
    fail(temporaryPath, "cannot close");
  if(std::rename(temporaryPath.c_str(), finalPath.c_str()) != 0)
    fail(finalPath, "cannot rename " + temporaryPath + " to it");
  isClosed = true;

  // Make the rename itself durable; some file systems cannot sync a folder, which is no error.
  const std::filesystem::path folder = std::filesystem::path(finalPath).parent_path();
  const int folderFd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if(folderFd >= 0)
  {
    ::fsync(folderFd);
    ::close(folderFd);
  }
}

template<typename T> void MatchLogWriter::append(MatchLogFormat::RecordType type, const T& data)
{
  const std::size_t start = buffer.size();
  buffer.push_back(type);
  buffer.resize(start + MatchLogFormat::recordHeadSize);
  try
  {
    MatchLogPayload::append(buffer, data);
  }
  catch(const std::invalid_argument& error)
  {
    buffer.resize(start);
    throw std::invalid_argument(finalPath + ": " + error.what());
  }
  const std::size_t length = buffer.size() - start - MatchLogFormat::recordHeadSize;
  if(length > MatchLogFormat::maxPayloadLength)
  {
    buffer.resize(start);
    throw std::invalid_argument(finalPath + ": a record of " + std::to_string(length) + " bytes is too long");
  }
  for(int i = 0; i < 4; ++i)
    buffer[start + 1 + i] = static_cast<unsigned char>(length >> (8 * i));
  const std::uint32_t crc = MatchLogCrc::compute(buffer.data() + start, buffer.size() - start);
  for(int i = 0; i < 4; ++i)
    buffer.push_back(static_cast<unsigned char>(crc >> (8 * i)));
}

void MatchLogWriter::checkWritable() const
{
  if(isClosed)
    throw std::logic_error(finalPath + ": the match log is closed");
  if(failed)
    throw std::runtime_error(temporaryPath + ": an earlier write failed");
}

void MatchLogWriter::flush()
{
  std::size_t written = 0;
  while(written < buffer.size())
  {
    const ssize_t n = ::write(fd, buffer.data() + written, buffer.size() - written);
    if(n <= 0)
    {
      if(n < 0 && errno == EINTR)
        continue;
      if(n == 0)
        errno = EIO;
      fail(temporaryPath, "cannot write");
    }
    written += static_cast<std::size_t>(n);
  }
  buffer.clear();
}

void MatchLogWriter::fail(const std::string& file, const std::string& what)
{
  const std::string reason = std::strerror(errno);
  failed = true;
  throw std::runtime_error(file + ": " + what + " (" + reason + ")");
}
