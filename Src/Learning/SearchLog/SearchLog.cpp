/**
 * @file Learning/SearchLog/SearchLog.cpp
 */

#include "SearchLog.h"
#include "SearchRecordPayload.h"

namespace
{
  MatchLogSearch decode(const std::string& path, const MatchLogRecord& record, std::size_t robots)
  {
    return MatchLogReader::decode(path, record, [&](const char* data, std::size_t size) { return SearchRecordPayload::decode(data, size, robots); });
  }
}

void SearchLog::write(MatchLogWriter& log, const MatchLogSearch& search)
{
  log.write(SearchRecordPayload::type, [&](std::string& payload) { SearchRecordPayload::append(payload, search, log.robots()); });
}

MatchLogSearch SearchLog::read(const MatchLogReader& reader)
{
  return decode(reader.fileName(), reader.addition(), reader.header().robots.size());
}

MatchLog SearchLog::read(const std::string& path, std::vector<MatchLogSearch>& searches)
{
  const MatchLog log = MatchLogReader::read(path, {SearchRecordPayload::type});
  searches.clear();
  for(const MatchLogRecord& record : log.additions)
    searches.push_back(decode(path, record, log.header.robots.size()));
  return log;
}
