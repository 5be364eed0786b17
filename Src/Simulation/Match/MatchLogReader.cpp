/**
 * @file Simulation/Match/MatchLogReader.cpp
 */

#include "MatchLogReader.h"
#include "Tools/Messages.h"
#include "MatchLogPayload.h"
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sys/stat.h>
#include <utility>

namespace
{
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
      default:
        return "type " + std::to_string(type);
    }
  }
}

MatchLogReader::MatchLogReader(const std::string& path, const std::vector<std::uint8_t>& additions) : path(path), additionTypes(additions)
{
  file.reset(std::fopen(path.c_str(), "rb"));
  if(!file)
    throw UnreadableFileError(path);
  struct stat info;
  if(fstat(fileno(file.get()), &info) != 0 || !S_ISREG(info.st_mode))
    fail(0, "not a regular file");
  size = static_cast<std::uint64_t>(info.st_size);
  std::setvbuf(file.get(), nullptr, _IOFBF, 1 << 16);

  char fileHeader[MatchLogFormat::fileHeaderSize];
  const std::size_t available = size < sizeof(fileHeader) ? static_cast<std::size_t>(size) : sizeof(fileHeader);
  if(std::fread(fileHeader, 1, available, file.get()) != available)
    fail(0, std::string("cannot read (") + std::strerror(errno) + ")");
  const std::size_t magicBytes = available < MatchLogFormat::magicSize ? available : MatchLogFormat::magicSize;
  if(std::memcmp(fileHeader, MatchLogFormat::magic, magicBytes) != 0)
    fail(0, "not a match log (the file does not start with \"MCSDALOG\")");
  if(available < sizeof(fileHeader))
    fail(0, "truncated: the file header at byte 0 needs " + std::to_string(sizeof(fileHeader)) + " bytes, the file ends at " + std::to_string(size));
  version = BinaryReader(fileHeader + MatchLogFormat::magicSize, 4, "the file header").u32();
  if(version < MatchLogFormat::oldestVersion || version > MatchLogFormat::version)
    fail(MatchLogFormat::magicSize, "unsupported format version " + std::to_string(version) + " (this program reads versions " + std::to_string(MatchLogFormat::oldestVersion) + " to " + std::to_string(MatchLogFormat::version) + ")");
  offset = sizeof(fileHeader);

  if(!readRecord())
    fail(offset, "truncated: the header record is missing, the file ends at " + std::to_string(size));
  if(recordType != MatchLogFormat::headerRecord)
    fail(recordOffset, where() + ": a " + typeName(recordType) + " record before the header record");
  decodeOwn(version, theHeader);
}

MatchLog MatchLogReader::read(const std::string& path, const std::vector<std::uint8_t>& additions)
{
  MatchLogReader reader(path, additions);
  MatchLog log;
  log.header = reader.header();
  for(MatchLogFormat::RecordType type = reader.next(); type != MatchLogFormat::endRecord; type = reader.next())
    if(type == MatchLogFormat::frameRecord)
      log.frames.push_back(reader.frame());
    else if(type == MatchLogFormat::eventRecord)
      log.events.push_back(reader.event());
    else
      log.additions.push_back(reader.addition());
  log.end = reader.end();
  return log;
}

MatchLogFormat::RecordType MatchLogReader::next()
{
  while(!ended)
  {
    if(!readRecord())
      fail(size, "truncated: the end record is missing after record " + std::to_string(recordNumber) + ", the file ends at " + std::to_string(size));
    if(recordType == MatchLogFormat::blockRecord && version >= MatchLogFormat::firstBlockVersion)
    {
      if(inBlock)
        fail(recordOffset, where() + ": a block record inside a compressed block");
      unpackBlock();
      continue;
    }
    switch(recordType)
    {
      case MatchLogFormat::headerRecord:
        fail(recordOffset, where() + ": a second header record");
      case MatchLogFormat::frameRecord:
        decodeOwn(theHeader.robots.size(), theFrame);
        ++frames;
        return MatchLogFormat::frameRecord;
      case MatchLogFormat::eventRecord:
        decodeOwn(theHeader.robots.size(), theEvent);
        ++events;
        return MatchLogFormat::eventRecord;
      case MatchLogFormat::endRecord:
        if(inBlock)
          fail(recordOffset, where() + ": an end record inside a compressed block");
        decodeOwn(theEnd);
        if(theEnd.frames != frames || theEnd.events != events)
          fail(recordOffset, where() + ": the end record counts " + std::to_string(theEnd.frames) + " frames and " + std::to_string(theEnd.events) + " events, the file has " + std::to_string(frames) + " and " + std::to_string(events));
        if(offset != size)
          fail(offset, "data after the end record (record " + std::to_string(recordNumber) + " ends at byte " + std::to_string(offset) + ", the file at " + std::to_string(size) + ")");
        ended = true;
        break;
      default:
        if(std::find(additionTypes.begin(), additionTypes.end(), recordType) == additionTypes.end())
        {
          ++skipped;
          break;
        }
        theAddition.type = recordType;
        theAddition.number = recordNumber;
        theAddition.offset = recordOffset;
        theAddition.inBlock = inBlock;
        theAddition.blockOffset = blockRecordOffset;
        theAddition.payload.assign(record, MatchLogFormat::recordHeadSize, record.size() - MatchLogFormat::recordOverhead);
        return static_cast<MatchLogFormat::RecordType>(recordType);
    }
  }
  return MatchLogFormat::endRecord;
}

bool MatchLogReader::readRecord()
{
  if(inBlock)
  {
    if(readRecordFromBlock())
      return true;
    inBlock = false;
  }
  if(offset == size)
    return false;
  recordOffset = offset;
  ++recordNumber;
  const std::uint64_t left = size - offset;
  const char* const fileEnd = ", the file ends at ";
  checkHeadFits(left, fileEnd, size);
  record.resize(MatchLogFormat::recordHeadSize);
  if(std::fread(record.data(), 1, MatchLogFormat::recordHeadSize, file.get()) != MatchLogFormat::recordHeadSize)
    fail(recordOffset, std::string("cannot read (") + std::strerror(errno) + ")");
  const std::uint64_t recordSize = readHead(record.data(), left, fileEnd, size);
  record.resize(static_cast<std::size_t>(recordSize));
  const std::size_t rest = static_cast<std::size_t>(recordSize) - MatchLogFormat::recordHeadSize;
  if(std::fread(record.data() + MatchLogFormat::recordHeadSize, 1, rest, file.get()) != rest)
    fail(recordOffset, std::string("cannot read (") + std::strerror(errno) + ")");
  if(!endsWithCrc32(record.data(), record.size()))
    fail(recordOffset, where() + ": checksum mismatch (corrupted)");
  offset += recordSize;
  return true;
}

bool MatchLogReader::readRecordFromBlock()
{
  if(blockPosition == block.size())
    return false;
  ++recordNumber;
  blockRecordOffset = blockPosition;
  const std::size_t left = block.size() - blockPosition;
  const char* const blockEnd = ", the block's content ends at byte ";
  checkHeadFits(left, blockEnd, block.size());
  const std::size_t recordSize = static_cast<std::size_t>(readHead(block.data() + blockPosition, left, blockEnd, block.size()));
  record.assign(block, blockPosition, recordSize);
  if(!endsWithCrc32(record.data(), record.size()))
    fail(recordOffset, where() + ": checksum mismatch (corrupted)");
  blockPosition += recordSize;
  return true;
}

void MatchLogReader::checkHeadFits(std::uint64_t left, const char* endsAt, std::uint64_t end) const
{
  if(left < MatchLogFormat::recordOverhead)
    fail(recordOffset, "truncated: " + where() + " needs at least " + std::to_string(MatchLogFormat::recordOverhead) + " bytes" + endsAt + std::to_string(end));
}

std::uint64_t MatchLogReader::readHead(const char* head, std::uint64_t left, const char* endsAt, std::uint64_t end)
{
  BinaryReader in(head, MatchLogFormat::recordHeadSize, "the record head");
  recordType = in.u8();
  const std::uint32_t length = in.u32();
  if(length > MatchLogFormat::maxPayloadLength)
    fail(recordOffset, where() + ": a payload length of " + std::to_string(length) + " bytes is over the limit of " + std::to_string(MatchLogFormat::maxPayloadLength) + " (corrupted)");
  const std::uint64_t recordSize = MatchLogFormat::recordOverhead + length;
  if(left < recordSize)
    fail(recordOffset, "truncated: " + where() + " needs " + std::to_string(recordSize) + " bytes" + endsAt + std::to_string(end));
  return recordSize;
}

void MatchLogReader::unpackBlock()
{
  const char* payload = record.data() + MatchLogFormat::recordHeadSize;
  const std::size_t payloadSize = record.size() - MatchLogFormat::recordOverhead;
  if(payloadSize < 4)
    fail(recordOffset, where() + ": a block record of " + std::to_string(payloadSize) + " bytes has no content size (corrupted)");
  const std::uint32_t contentSize = BinaryReader(payload, 4, "the block record").u32();
  if(contentSize > MatchLogFormat::maxBlockContentSize)
    fail(recordOffset, where() + ": a block content of " + std::to_string(contentSize) + " bytes is over the limit of " + std::to_string(MatchLogFormat::maxBlockContentSize) + " (corrupted)");
  const char* frame = payload + 4;
  const std::size_t frameSize = payloadSize - 4;
  const unsigned long long declared = ZSTD_getFrameContentSize(frame, frameSize);
  if(declared != contentSize)
    fail(recordOffset, where() + ": the compressed block " + (declared == ZSTD_CONTENTSIZE_ERROR || declared == ZSTD_CONTENTSIZE_UNKNOWN ? std::string("is no zstd frame of known size") : "holds " + std::to_string(declared) + " bytes") + ", its record says " + std::to_string(contentSize) + " (corrupted)");
  if(!decompressor)
    decompressor.reset(ZSTD_createDCtx());
  if(!decompressor)
    fail(recordOffset, where() + ": cannot set up the zstd decompressor");
  block.resize(contentSize);
  const std::size_t unpacked = ZSTD_decompressDCtx(decompressor.get(), block.data(), block.size(), frame, frameSize);
  if(ZSTD_isError(unpacked) || unpacked != contentSize)
    fail(recordOffset, where() + ": the compressed block does not decompress (" + (ZSTD_isError(unpacked) ? ZSTD_getErrorName(unpacked) : "too short") + ", corrupted)");
  blockPosition = 0;
  inBlock = true;
  --recordNumber; // Records are numbered as if they stood in the file: the block is not one of them.
}

MatchLogRecord MatchLogReader::place() const
{
  MatchLogRecord current;
  current.number = recordNumber;
  current.offset = recordOffset;
  current.inBlock = inBlock;
  current.blockOffset = blockRecordOffset;
  return current;
}

template<typename... Arguments> void MatchLogReader::decodeOwn(Arguments&&... arguments)
{
  try
  {
    MatchLogPayload::decode(record.data() + MatchLogFormat::recordHeadSize, record.size() - MatchLogFormat::recordOverhead, std::forward<Arguments>(arguments)...);
  }
  catch(const BinaryReadError& error)
  {
    payloadFailure(path, place(), error);
  }
}

void MatchLogReader::payloadFailure(const std::string& path, const MatchLogRecord& place, const BinaryReadError& error)
{
  // In a block the file offset is the block's (its content is compressed); where() names the byte of the content.
  const std::uint64_t at = place.inBlock ? place.offset : place.offset + MatchLogFormat::recordHeadSize + error.offset;
  throw MatchLogError(path, at, where(place) + ": " + error.what());
}

std::string MatchLogReader::where(const MatchLogRecord& place)
{
  if(place.inBlock)
    return "record " + std::to_string(place.number) + " (byte " + std::to_string(place.blockOffset) + " of the compressed block at byte " + std::to_string(place.offset) + ")";
  return "record " + std::to_string(place.number) + " at byte " + std::to_string(place.offset);
}

void MatchLogReader::fail(std::uint64_t at, const std::string& message) const
{
  throw MatchLogError(path, at, message);
}
