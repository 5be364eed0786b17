/**
 * @file MatchLogFuzzer.cpp
 *
 * libFuzzer target for the match log reader, search records included (SearchLog::read, which
 * reads with MatchLogReader::read): the input is the log's bytes, read as they are and again
 * with the CRC-32 of every record made to match, so that the fuzzer gets to the payloads. A
 * MatchLogError is the expected answer to bad input; anything else that escapes, a crash, a
 * sanitizer report, a hang or a blow-up of memory is a finding. Built and run by Make/fuzz.
 */

#include "FuzzInput.h"
#include "Learning/SearchLog/SearchLog.h"

namespace
{
  void read(const std::string& bytes)
  {
    const std::string path = FuzzInput::file(bytes, "match.log");
    try
    {
      std::vector<MatchLogSearch> searches;
      const MatchLog log = SearchLog::read(path, searches);
      FuzzInput::report("log: " + std::to_string(log.frames.size()) + " frames, " + std::to_string(log.events.size()) + " events, " + std::to_string(searches.size()) + " searches");
    }
    catch(const MatchLogError& error)
    {
      FuzzInput::report(std::string("MatchLogError: ") + error.what());
    }
  }

  /** The bytes with every whole record after the file header given the CRC-32 of its type, length and payload. */
  std::string sealed(std::string bytes)
  {
    std::size_t offset = MatchLogFormat::fileHeaderSize;
    while(offset + MatchLogFormat::recordOverhead <= bytes.size())
    {
      BinaryReader head(bytes.data() + offset + 1, 4, "the record head");
      const std::uint64_t end = offset + MatchLogFormat::recordOverhead + std::uint64_t(head.u32());
      if(end > bytes.size())
        break;
      FuzzInput::sealCrc32(bytes, offset, static_cast<std::size_t>(end));
      offset = static_cast<std::size_t>(end);
    }
    return bytes;
  }
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzInput::asItIsAndSealed(data, size, read, sealed);
  return 0;
}
