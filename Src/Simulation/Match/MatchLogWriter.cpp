/**
 * @file Simulation/Match/MatchLogWriter.cpp
 */

#include "MatchLogWriter.h"
#include "MatchLogPayload.h"
#include "Tools/Streams/BinaryRecord.h"
#include <limits>
#include <stdexcept>

MatchLogWriter::MatchLogWriter(const std::string& path, const MatchLogHeader& header, Packing packing) : finalPath(path), robotCount(header.robots.size())
{
  buffer.reserve(MatchLogFormat::blockContentSize + (1 << 16));
  BinaryWriter out(buffer);
  out.bytes(MatchLogFormat::magic, MatchLogFormat::magicSize);
  out.u32(MatchLogFormat::version);
  append(buffer, MatchLogFormat::headerRecord, [&](std::string& payload) { MatchLogPayload::append(payload, header); });
  block.reserve(MatchLogFormat::blockContentSize + (1 << 16));
  if(packing == Packing::blocks)
    compressor.reset(ZSTD_createCCtx());
  if(packing == Packing::blocks && (!compressor || ZSTD_isError(ZSTD_CCtx_setParameter(compressor.get(), ZSTD_c_compressionLevel, MatchLogFormat::compressionLevel)) || ZSTD_isError(ZSTD_CCtx_setParameter(compressor.get(), ZSTD_c_checksumFlag, 1))))
    throw std::runtime_error(path + ": cannot set up the zstd compressor");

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
  append(block, MatchLogFormat::frameRecord, [&](std::string& payload) { MatchLogPayload::append(payload, frame); });
  ++frameCount;
  packIfFull();
}

void MatchLogWriter::write(const MatchLogEvent& event)
{
  checkWritable();
  if(eventCount == std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument(finalPath + ": too many events");
  append(block, MatchLogFormat::eventRecord, [&](std::string& payload) { MatchLogPayload::append(payload, event); });
  ++eventCount;
  packIfFull();
}

void MatchLogWriter::write(std::uint8_t type, const Encode& encode)
{
  checkWritable();
  if(!MatchLogFormat::isAddition(type))
    throw std::invalid_argument(finalPath + ": type " + std::to_string(type) + " is one of the log's own records, not an addition");
  append(block, type, encode);
  ++additionCount;
  packIfFull();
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
  if(!block.empty())
    packBlock();
  append(buffer, MatchLogFormat::endRecord, [&](std::string& payload) { MatchLogPayload::append(payload, end); });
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

void MatchLogWriter::append(std::string& target, std::uint8_t type, const Encode& encode)
{
  // The payload is encoded in place after a head whose length is filled in afterwards.
  const std::size_t start = target.size();
  target.append(MatchLogFormat::recordHeadSize, '\0');
  try
  {
    encode(target);
  }
  catch(const std::invalid_argument& error)
  {
    target.resize(start);
    throw std::invalid_argument(finalPath + ": " + error.what());
  }
  const std::size_t length = target.size() - start - MatchLogFormat::recordHeadSize;
  if(length > MatchLogFormat::maxPayloadLength)
  {
    target.resize(start);
    throw std::invalid_argument(finalPath + ": a record of " + std::to_string(length) + " bytes is too long");
  }
  target[start] = static_cast<char>(type);
  for(int i = 0; i < 4; ++i)
    target[start + 1 + i] = static_cast<char>((length >> (8 * i)) & 0xFF);
  BinaryWriter(target).crc32(start);
}

void MatchLogWriter::packIfFull()
{
  if(block.size() >= MatchLogFormat::blockContentSize)
    packBlock();
}

void MatchLogWriter::packBlock()
{
  if(!compressor) // Packing::records: the records as they are
  {
    buffer += block;
    block.clear();
    flush();
    return;
  }
  compressed.resize(ZSTD_compressBound(block.size()));
  const std::size_t size = ZSTD_compress2(compressor.get(), compressed.data(), compressed.size(), block.data(), block.size());
  if(ZSTD_isError(size))
  {
    failed = true;
    throw std::runtime_error(finalPath + ": zstd cannot compress a block (" + ZSTD_getErrorName(size) + ")");
  }
  compressed.resize(size);
  append(buffer, MatchLogFormat::blockRecord, [&](std::string& payload) {
    BinaryWriter out(payload);
    out.u32(static_cast<std::uint32_t>(block.size()));
    out.bytes(compressed);
  });
  block.clear();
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
