/**
 * @file Simulation/Match/MatchLogWriter.cpp
 */

#include "MatchLogWriter.h"
#include "MatchLogPayload.h"
#include "Tools/Streams/BinaryRecord.h"
#include <limits>
#include <stdexcept>

MatchLogWriter::MatchLogWriter(const std::string& path, const MatchLogHeader& header) : finalPath(path), robotCount(header.robots.size())
{
  buffer.reserve(MatchLogFormat::flushSize * 2);
  BinaryWriter out(buffer);
  out.bytes(MatchLogFormat::magic, MatchLogFormat::magicSize);
  out.u32(MatchLogFormat::version);
  append(MatchLogFormat::headerRecord, [&](std::string& payload) { MatchLogPayload::append(payload, header); });

  file = std::make_unique<OutputFile>(path, ".part");
  flush(); // So that a file that cannot be written fails now rather than later (the destructor of file removes it).
}

MatchLogWriter::~MatchLogWriter() = default;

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
  try
  {
    file->commit();
  }
  catch(...)
  {
    failed = true;
    throw;
  }
  isClosed = true;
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
    throw std::runtime_error(finalPath + ": an earlier write failed");
}

void MatchLogWriter::flush()
{
  try
  {
    file->write(buffer);
  }
  catch(...)
  {
    failed = true;
    throw;
  }
  buffer.clear();
}
