/**
 * @file Simulation/Match/MatchLogWriter.cpp
 */

#include "MatchLogWriter.h"
#include "MatchLogPayload.h"
#include "Tools/Streams/BinaryRecord.h"
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <unistd.h>

MatchLogWriter::MatchLogWriter(const std::string& path, const MatchLogHeader& header) : finalPath(path), temporaryPath(path + ".part"), robotCount(header.robots.size())
{
  buffer.reserve(MatchLogFormat::flushSize * 2);
  BinaryWriter out(buffer);
  out.bytes(MatchLogFormat::magic, MatchLogFormat::magicSize);
  out.u32(MatchLogFormat::version);
  append(MatchLogFormat::headerRecord, [&](std::string& payload) { MatchLogPayload::append(payload, header); });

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
  if(frame.robots.size() != robotCount)
    throw std::invalid_argument(finalPath + ": a frame with " + std::to_string(frame.robots.size()) + " robots, the header names " + std::to_string(robotCount));
  if(frameCount == std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument(finalPath + ": too many frames");
  append(MatchLogFormat::frameRecord, [&](std::string& payload) { MatchLogPayload::append(payload, frame); });
  ++frameCount;
  flushIfFull();
}

void MatchLogWriter::write(const MatchLogEvent& event)
{
  checkWritable();
  if(eventCount == std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument(finalPath + ": too many events");
  append(MatchLogFormat::eventRecord, [&](std::string& payload) { MatchLogPayload::append(payload, event); });
  ++eventCount;
  flushIfFull();
}

void MatchLogWriter::write(std::uint8_t type, const Encode& encode)
{
  checkWritable();
  if(!MatchLogFormat::isAddition(type))
    throw std::invalid_argument(finalPath + ": type " + std::to_string(type) + " is one of the log's own records, not an addition");
  append(type, encode);
  ++additionCount;
  flushIfFull();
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
  append(MatchLogFormat::endRecord, [&](std::string& payload) { MatchLogPayload::append(payload, end); });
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

void MatchLogWriter::append(std::uint8_t type, const Encode& encode)
{
  payload.clear();
  try
  {
    encode(payload);
  }
  catch(const std::invalid_argument& error)
  {
    throw std::invalid_argument(finalPath + ": " + error.what());
  }
  if(payload.size() > MatchLogFormat::maxPayloadLength)
    throw std::invalid_argument(finalPath + ": a record of " + std::to_string(payload.size()) + " bytes is too long");
  const std::size_t start = buffer.size();
  BinaryWriter out(buffer);
  out.u8(type);
  out.u32(static_cast<std::uint32_t>(payload.size()));
  out.bytes(payload);
  out.crc32(start);
}

void MatchLogWriter::flushIfFull()
{
  if(buffer.size() >= MatchLogFormat::flushSize)
    flush();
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
