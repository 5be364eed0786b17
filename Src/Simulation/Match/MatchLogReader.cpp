/**
 * @file Simulation/Match/MatchLogReader.cpp
 */

#include "MatchLogReader.h"
#include "MatchLogCrc.h"
#include "MatchLogError.h"
#include "MatchLogPayload.h"
#include <cerrno>
#include <cstring>
#include <sys/stat.h>
#include <utility>

namespace
{
  std::uint32_t getU32(const unsigned char* bytes)
  {
    return static_cast<std::uint32_t>(bytes[0]) | static_cast<std::uint32_t>(bytes[1]) << 8 |
      static_cast<std::uint32_t>(bytes[2]) << 16 | static_cast<std::uint32_t>(bytes[3]) << 24;
  }

  std::string typeName(std::uint8_t type)
  {
    switch(type)
    {
      case MatchLogFormat::headerRecord:
        return "header";
      case MatchLogFormat::frameRecord:
        return "frame";
      case MatchLogFormat::eventRecord:
        return "event";
      case MatchLogFormat::endRecord:
        return "end";
      case MatchLogFormat::searchRecord:
        return "search";
      default:
        return "type " + std::to_string(type);
    }
  }
}

MatchLogReader::MatchLogReader(const std::string& path) : path(path)
{
  file.reset(std::fopen(path.c_str(), "rb"));
  if(!file)
    fail(0, std::string("cannot open (") + std::strerror(errno) + ")");
  struct stat info;
  if(fstat(fileno(file.get()), &info) != 0 || !S_ISREG(info.st_mode))
    fail(0, "not a regular file");
  size = static_cast<std::uint64_t>(info.st_size);
  std::setvbuf(file.get(), nullptr, _IOFBF, 1 << 16);

  unsigned char fileHeader[MatchLogFormat::fileHeaderSize];
  const std::size_t available = size < sizeof(fileHeader) ? static_cast<std::size_t>(size) : sizeof(fileHeader);
  if(std::fread(fileHeader, 1, available, file.get()) != available)
    fail(0, std::string("cannot read (") + std::strerror(errno) + ")");
  const std::size_t magicBytes = available < MatchLogFormat::magicSize ? available : MatchLogFormat::magicSize;
  if(std::memcmp(fileHeader, MatchLogFormat::magic, magicBytes) != 0)
    fail(0, "not a match log (the file does not start with \"MCSDALOG\")");
  if(available < sizeof(fileHeader))
    fail(0, "truncated: the file header at byte 0 needs " + std::to_string(sizeof(fileHeader)) + " bytes, the file ends at " + std::to_string(size));
  const std::uint32_t version = getU32(fileHeader + MatchLogFormat::magicSize);
  if(version != MatchLogFormat::version)
    fail(MatchLogFormat::magicSize, "unsupported format version " + std::to_string(version) + " (this program reads version " + std::to_string(MatchLogFormat::version) + ")");
  offset = sizeof(fileHeader);

  if(!readRecord())
    fail(offset, "truncated: the header record is missing, the file ends at " + std::to_string(size));
  if(recordType != MatchLogFormat::headerRecord)
    fail(recordOffset, where() + ": a " + typeName(recordType) + " record before the header record");
  decode(theHeader);
}

MatchLog MatchLogReader::read(const std::string& path)
{
  MatchLogReader reader(path);
  MatchLog log;
  log.header = reader.header();
  for(MatchLogFormat::RecordType type = reader.next(); type != MatchLogFormat::endRecord; type = reader.next())
    if(type == MatchLogFormat::frameRecord)
      log.frames.push_back(reader.frame());
    else if(type == MatchLogFormat::eventRecord)
      log.events.push_back(reader.event());
    else
      log.searches.push_back(reader.search());
  log.end = reader.end();
  return log;
}

MatchLogFormat::RecordType MatchLogReader::next()
{
  while(!ended)
  {
    if(!readRecord())
      fail(size, "truncated: the end record is missing after record " + std::to_string(recordNumber) + ", the file ends at " + std::to_string(size));
    switch(recordType)
    {
      case MatchLogFormat::headerRecord:
        fail(recordOffset, where() + ": a second header record");
      case MatchLogFormat::frameRecord:
        decode(theHeader.robots.size(), theFrame);
        ++frames;
        return MatchLogFormat::frameRecord;
      case MatchLogFormat::eventRecord:
        decode(theEvent);
        ++events;
        return MatchLogFormat::eventRecord;
      case MatchLogFormat::searchRecord:
        decode(theHeader.robots.size(), theSearch);
        return MatchLogFormat::searchRecord;
      case MatchLogFormat::endRecord:
        decode(theEnd);
        if(theEnd.frames != frames || theEnd.events != events)
          fail(recordOffset, where() + ": the end record counts " + std::to_string(theEnd.frames) + " frames and " + std::to_string(theEnd.events) + " events, the file has " + std::to_string(frames) + " and " + std::to_string(events));
        if(offset != size)
          fail(offset, "data after the end record (record " + std::to_string(recordNumber) + " ends at byte " + std::to_string(offset) + ", the file at " + std::to_string(size) + ")");
        ended = true;
        break;
      default:
        ++skipped; // A later addition to the format.
    }
  }
  return MatchLogFormat::endRecord;
}

bool MatchLogReader::readRecord()
{
  if(offset == size)
    return false;
  recordOffset = offset;
  ++recordNumber;
  const std::uint64_t left = size - offset;
  if(left < MatchLogFormat::recordOverhead)
    fail(recordOffset, "truncated: " + where() + " needs at least " + std::to_string(MatchLogFormat::recordOverhead) + " bytes, the file ends at " + std::to_string(size));
  record.resize(MatchLogFormat::recordHeadSize);
  if(std::fread(record.data(), 1, MatchLogFormat::recordHeadSize, file.get()) != MatchLogFormat::recordHeadSize)
    fail(recordOffset, std::string("cannot read (") + std::strerror(errno) + ")");
  recordType = record[0];
  const std::uint32_t length = getU32(record.data() + 1);
  if(length > MatchLogFormat::maxPayloadLength)
    fail(recordOffset, where() + ": a payload length of " + std::to_string(length) + " bytes is over the limit of " + std::to_string(MatchLogFormat::maxPayloadLength) + " (corrupted)");
  const std::uint64_t recordSize = MatchLogFormat::recordOverhead + length;
  if(left < recordSize)
    fail(recordOffset, "truncated: " + where() + " needs " + std::to_string(recordSize) + " bytes, the file ends at " + std::to_string(size));
  record.resize(static_cast<std::size_t>(recordSize));
  const std::size_t rest = static_cast<std::size_t>(recordSize) - MatchLogFormat::recordHeadSize;
  if(std::fread(record.data() + MatchLogFormat::recordHeadSize, 1, rest, file.get()) != rest)
    fail(recordOffset, std::string("cannot read (") + std::strerror(errno) + ")");
  const std::size_t checked = MatchLogFormat::recordHeadSize + length;
  if(MatchLogCrc::compute(record.data(), checked) != getU32(record.data() + checked))
    fail(recordOffset, where() + ": checksum mismatch (corrupted)");
  offset += recordSize;
  return true;
}

template<typename... Arguments> void MatchLogReader::decode(Arguments&&... arguments)
{
  const std::size_t length = record.size() - MatchLogFormat::recordOverhead;
  try
  {
    MatchLogPayload::decode(record.data() + MatchLogFormat::recordHeadSize, length, std::forward<Arguments>(arguments)...);
  }
  catch(const MatchLogPayload::Error& error)
  {
    fail(recordOffset + MatchLogFormat::recordHeadSize + error.offset, where() + ": " + error.what());
  }
}

std::string MatchLogReader::where() const
{
  return "record " + std::to_string(recordNumber) + " at byte " + std::to_string(recordOffset);
}

void MatchLogReader::fail(std::uint64_t at, const std::string& message) const
{
  throw MatchLogError(path, at, message);
}
