/**
 * @file Learning/SearchLog/SearchLog.h
 *
 * MCSDA's searches in match logs: written as search records (SearchRecordPayload) and read back
 * with the match log's messages, "FILE: byte X: record N at byte Y: ...".
 */

#pragma once

#include "Simulation/Match/MatchLogReader.h"
#include "Simulation/Match/MatchLogSearch.h"
#include "Simulation/Match/MatchLogWriter.h"
#include "SearchRecordPayload.h"
#include <string>
#include <vector>

namespace SearchLog
{
  /** Appends a search record; throws std::invalid_argument "PATH: ..." for a search the format does not describe (nothing is written then). */
  void write(MatchLogWriter& log, const MatchLogSearch& search);

  /** The search of the addition a reader given the search record's type has just returned. Throws MatchLogError. */
  MatchLogSearch read(const MatchLogReader& reader);

  /** Reads the match log at path whole (MatchLogReader::read) and its searches into searches, in the order written. Throws MatchLogError. */
  MatchLog read(const std::string& path, std::vector<MatchLogSearch>& searches);
}
