/**
 * @file Apps/Commands/LogCommand.cpp
 *
 * mcsda log info FILE: reads a match log (streaming, so a long match needs little memory) and
 * prints its summary, or the reader's "file: byte offset: message".
 */

#include "CommandLine.h"
#include "Learning/SearchLog/SearchLog.h"
#include "Learning/SearchLog/SearchSummary.h"
#include "Simulation/Match/MatchLogError.h"
#include "Simulation/Match/MatchLogReader.h"
#include "Simulation/World/SimEvent.h"
#include <algorithm>
#include <cstdio>
#include <iostream>

namespace
{
  const char* const usage =
    "Usage: mcsda log info FILE\n\n"
    "Reads a match log (Docs/MatchLog.md) and prints its summary: format version, seed, scene,\n"
    "robots and scenarios per team, frames, duration (match time, h:mm:ss), final score and the\n"
    "number of events of each type. Exit 0 if the log is complete and intact; otherwise\n"
    "'FILE: byte OFFSET: message' (not a match log, unsupported version, truncated, checksum\n"
    "mismatch, malformed record) on stderr and exit 2.\n";

  /** The event types with their names in the summary, in SimEvent::Type order. */
  const char* const eventNames[] = {"touches", "kicks", "goals", "outs", "game state changes", "penalties", "unpenalized", "falls", "placements"};
  constexpr std::size_t eventTypes = sizeof(eventNames) / sizeof(*eventNames);
  static_assert(SimEvent::placement + 1 == eventTypes, "an event type without a name");

  std::string duration(std::uint32_t milliseconds)
  {
    const std::uint32_t seconds = milliseconds / 1000;
    char text[32];
    std::snprintf(text, sizeof(text), "%u:%02u:%02u", seconds / 3600, seconds / 60 % 60, seconds % 60);
    return text;
  }

  void printTeams(const MatchLogHeader& header)
  {
    int robots[2] = {0, 0};
    std::vector<std::string> scenarios[2];
    for(const MatchLogRobot& robot : header.robots)
    {
      ++robots[robot.team];
      std::vector<std::string>& names = scenarios[robot.team];
      if(std::find(names.begin(), names.end(), robot.scenario) == names.end())
        names.push_back(robot.scenario);
    }
    std::cout << "robots: " << robots[0] << " + " << robots[1] << "\n";
    for(int team = 0; team < 2; ++team)
    {
      std::cout << "team " << team + 1 << " (team number " << header.teamNumbers[team] << "): " << robots[team] << " robots, scenarios ";
      for(std::size_t i = 0; i < scenarios[team].size(); ++i)
        std::cout << (i ? ", " : "") << scenarios[team][i];
      std::cout << (scenarios[team].empty() ? "-\n" : "\n");
    }
    for(const MatchLogRobot& robot : header.robots)
      std::cout << "  " << robot.name << ": team " << robot.team + 1 << " player " << static_cast<int>(robot.number) << ", colour "
                << (robot.teamColor.empty() ? "-" : robot.teamColor) << ", scenario " << robot.scenario << "\n";
  }

  int run(const std::vector<std::string>& arguments)
  {
    if(arguments.size() != 2 || arguments[0] != "info")
    {
      std::cerr << usage;
      return CommandLine::badInput;
    }
    try
    {
      MatchLogReader reader(arguments[1], {SearchRecordPayload::type});
      std::size_t counts[eventTypes] = {};
      std::size_t otherEvents = 0;
      SearchSummary searches;
      for(MatchLogFormat::RecordType type = reader.next(); type != MatchLogFormat::endRecord; type = reader.next())
        if(type == MatchLogFormat::eventRecord)
          ++(reader.event().type < eventTypes ? counts[reader.event().type] : otherEvents);
        else if(type == SearchRecordPayload::type)
          searches.add(SearchLog::read(reader));
      const MatchLogHeader& header = reader.header();
      const MatchLogEnd& end = reader.end();
      std::cout << arguments[1] << ": match log, format version " << MatchLogFormat::version << ", " << reader.fileSize() << " bytes\n"
                << "seed: " << header.seed << "\n"
                << "scene: " << header.scene << "\n"
                << "config: " << header.configDirectory << "\n"
                << "created: " << header.created << "\n"
                << "step " << header.stepDuration << " ms, behaviour " << header.behaviorRate << " Hz, half " << duration(header.halfDuration) << "\n";
      printTeams(header);
      std::cout << "frames: " << end.frames << "\n"
                << "duration: " << duration(end.time) << " (match time)\n"
                << "final score: " << static_cast<int>(end.score[0]) << ":" << static_cast<int>(end.score[1]) << "\n"
                << "events: " << end.events << "\n";
      for(std::size_t i = 0; i < eventTypes; ++i)
        std::cout << "  " << eventNames[i] << ": " << counts[i] << "\n";
      if(otherEvents)
        std::cout << "  other: " << otherEvents << "\n";
      if(searches.decisions)
      {
        std::printf("MCSDA searches: %zu decisions at %.2f s to %.2f s (match time), %zu rollouts\n", searches.decisions, searches.first / 1000.0, searches.last / 1000.0,
          searches.rollouts);
        std::printf("  the policy chose the best action: %zu (%.1f %%); mean V(s,a*) - V(s,policy): %.4f\n", searches.followed, 100.0 * searches.followedShare(),
          searches.meanLoss());
      }
      if(reader.skippedRecords())
        std::cout << "skipped records of later format additions: " << reader.skippedRecords() << "\n";
      return 0;
    }
    catch(const MatchLogError& error)
    {
      std::cerr << error.what() << "\n";
      return CommandLine::badInput;
    }
  }
}

MCSDA_COMMAND(log, "log", "print the summary of a match log (log info)", usage, run);
