/**
 * @file Apps/Commands/LogCommand.cpp
 *
 * mcsda log info FILE: reads a match log (streaming, so a long match needs little memory) and
 * prints its summary, or the reader's "file: byte offset: message".
 */

#include "CommandLine.h"
#include "CommonOptions.h"
#include "LogRoots.h"
#include "Results.h"
#include "Learning/SearchLog/SearchLog.h"
#include "Learning/SearchLog/SearchSummary.h"
#include "Simulation/Match/MatchLogError.h"
#include "Simulation/Match/MatchLogPaths.h"
#include "Simulation/Match/MatchLogReader.h"
#include "Simulation/World/SimEvent.h"
#include "Tools/Streams/SimpleMap.h"
#include <algorithm>
#include <iostream>
#include <memory>

namespace
{
  const char* const description =
    "info reads a match log (Docs/MatchLog.md) and prints its summary: format version, seed, scene,\n"
    "where its scene and configuration folder are found here (as render looks for them), the\n"
    "robots and scenarios per team, frames, duration (match time, h:mm:ss), final score and the number\n"
    "of events of each type. Exit 0 if the log is complete and intact; otherwise 'FILE: byte OFFSET:\n"
    "message' (not a match log, unsupported version, truncated, checksum mismatch, malformed record) on\n"
    "stderr and exit 2.\n";

  /** The event types with their names in the summary, in SimEvent::Type order. */
  const char* const eventNames[] = {"touches", "kicks", "goals", "outs", "game state changes", "penalties", "unpenalized", "falls", "placements"};
  constexpr std::size_t eventTypes = sizeof(eventNames) / sizeof(*eventNames);
  static_assert(SimEvent::placement + 1 == eventTypes, "an event type without a name");

  struct Options
  {
    std::string file, json;
  };

  /** What the log holds beyond its header and end: the events by type and the searches. */
  struct Contents
  {
    std::size_t counts[eventTypes] = {};
    std::size_t otherEvents = 0;
    SearchSummary searches;
  };

  /** Where the log's scene and configuration folder are on this machine (MatchLogPaths), or why not. */
  struct Here
  {
    std::string scene, configDirectory; /**< Empty if not found */
    std::string sceneProblem, configProblem; /**< Why not found, or a different scene's warning */
  };

  Here locate(const std::string& file, const MatchLogHeader& header)
  {
    Here here;
    const std::vector<std::string> roots = LogRoots::of(file);
    try
    {
      here.scene = MatchLogPaths::scene(file, header, roots, "", here.sceneProblem);
    }
    catch(const ConfigError& error)
    {
      here.sceneProblem = error.what();
    }
    try
    {
      here.configDirectory = MatchLogPaths::configDirectory(file, header, roots, "");
    }
    catch(const ConfigError& error)
    {
      here.configProblem = error.what();
    }
    return here;
  }

  std::string crcText(std::uint32_t crc)
  {
    return crc ? Figures::format(" (CRC-32 0x%08x)", crc) : std::string();
  }

  std::string duration(std::uint32_t milliseconds)
  {
    const std::uint32_t seconds = milliseconds / 1000;
    return Figures::format("%u:%02u:%02u", seconds / 3600, seconds / 60 % 60, seconds % 60);
  }

  /** The scenarios of a team's robots, each once, in order of appearance. */
  std::vector<std::string> scenariosOf(const MatchLogHeader& header, int team)
  {
    std::vector<std::string> names;
    for(const MatchLogRobot& robot : header.robots)
      if(robot.team == team && std::find(names.begin(), names.end(), robot.scenario) == names.end())
        names.push_back(robot.scenario);
    return names;
  }

  void printTeams(std::ostream& out, const MatchLogHeader& header)
  {
    int robots[2] = {0, 0};
    for(const MatchLogRobot& robot : header.robots)
      ++robots[robot.team];
    out << "robots: " << robots[0] << " + " << robots[1] << "\n";
    for(int team = 0; team < 2; ++team)
    {
      const std::vector<std::string> scenarios = scenariosOf(header, team);
      out << "team " << team + 1 << " (team number " << header.teamNumbers[team] << "): " << Figures::count(robots[team], "robot", "robots") << ", "
          << (scenarios.size() == 1 ? "scenario " : "scenarios ");
      for(std::size_t i = 0; i < scenarios.size(); ++i)
        out << (i ? ", " : "") << scenarios[i];
      out << (scenarios.empty() ? "-\n" : "\n");
    }
    for(const MatchLogRobot& robot : header.robots)
      out << "  " << robot.name << ": team " << robot.team + 1 << " player " << static_cast<int>(robot.number) << ", colour " << (robot.teamColor.empty() ? "-" : robot.teamColor)
          << ", scenario " << robot.scenario << "\n";
  }

  void print(Results& results, const std::string& file, const MatchLogReader& reader, const Contents& contents, const Here& here)
  {
    const MatchLogHeader& header = reader.header();
    const MatchLogEnd& end = reader.end();
    std::ostream& out = results.text();
    out << file << ": match log, format version " << header.version << ", " << reader.fileSize() << " bytes\n"
        << "seed: " << header.seed << "\n"
        << "scene: " << header.scene << crcText(header.sceneCrc) << "\n"
        << "  here: " << (here.scene.empty() ? "not found" : here.scene) << (here.sceneProblem.empty() ? "" : " (" + here.sceneProblem + ")") << "\n"
        << "config: " << header.configDirectory << "\n"
        << "  here: " << (here.configDirectory.empty() ? "not found (" + here.configProblem + ")" : here.configDirectory) << "\n"
        << "created: " << header.created << "\n"
        << "step " << header.stepDuration << " ms, behaviour " << header.behaviorRate << " Hz, half " << duration(header.halfDuration) << "\n";
    printTeams(out, header);
    out << "frames: " << end.frames << "\n"
        << "duration: " << duration(end.time) << " (match time)\n"
        << "final score: " << static_cast<int>(end.score[0]) << ":" << static_cast<int>(end.score[1]) << "\n"
        << "events: " << end.events << "\n";
    for(std::size_t i = 0; i < eventTypes; ++i)
      out << "  " << eventNames[i] << ": " << contents.counts[i] << "\n";
    if(contents.otherEvents)
      out << "  other: " << contents.otherEvents << "\n";
    const SearchSummary& searches = contents.searches;
    if(searches.decisions)
    {
      results.print("MCSDA searches: %s at %.2f s to %.2f s (match time), %s\n", Figures::count(static_cast<long long>(searches.decisions), "decision", "decisions").c_str(),
        searches.first / 1000.0, searches.last / 1000.0, Figures::count(static_cast<long long>(searches.rollouts), "rollout", "rollouts").c_str());
      results.print("  the policy chose the best action: %zu (%.1f %%); mean V(s,a*) - V(s,policy): %.4f\n", searches.followed, 100.0 * searches.followedShare(), searches.meanLoss());
    }
    if(reader.skippedRecords())
      out << "skipped records of later format additions: " << reader.skippedRecords() << "\n";
  }

  nlohmann::json json(const std::string& file, const MatchLogReader& reader, const Contents& contents, const Here& here)
  {
    const MatchLogHeader& header = reader.header();
    const MatchLogEnd& end = reader.end();
    nlohmann::json robots = nlohmann::json::array();
    for(const MatchLogRobot& robot : header.robots)
      robots.push_back({{"name", robot.name}, {"team", robot.team + 1}, {"number", robot.number}, {"teamColor", robot.teamColor}, {"scenario", robot.scenario}});
    nlohmann::json events = nlohmann::json::object();
    for(std::size_t i = 0; i < eventTypes; ++i)
      events[eventNames[i]] = contents.counts[i];
    events["other"] = contents.otherEvents;
    const SearchSummary& searches = contents.searches;
    const auto found = [](const std::string& path) { return path.empty() ? nlohmann::json() : nlohmann::json(path); };
    return {{"file", file}, {"version", header.version}, {"bytes", reader.fileSize()}, {"seed", header.seed}, {"scene", header.scene}, {"sceneCrc32", header.sceneCrc},
      {"sceneHere", found(here.scene)}, {"configDirectory", header.configDirectory}, {"configDirectoryHere", found(here.configDirectory)}, {"created", header.created}, {"stepDuration", header.stepDuration}, {"behaviorRate", header.behaviorRate},
      {"halfDuration", header.halfDuration}, {"teamNumbers", {header.teamNumbers[0], header.teamNumbers[1]}}, {"robots", robots}, {"frames", end.frames}, {"time", end.time},
      {"score", {end.score[0], end.score[1]}}, {"events", events},
      {"searches", {{"decisions", searches.decisions}, {"followed", searches.followed}, {"rollouts", searches.rollouts}, {"meanLoss", searches.meanLoss()}}},
      {"skippedRecords", reader.skippedRecords()}};
  }

  int info(const Options& options)
  {
    try
    {
      MatchLogReader reader(options.file, {SearchRecordPayload::type});
      Contents contents;
      for(MatchLogFormat::RecordType type = reader.next(); type != MatchLogFormat::endRecord; type = reader.next())
        if(type == MatchLogFormat::eventRecord)
          ++(reader.event().type < eventTypes ? contents.counts[reader.event().type] : contents.otherEvents);
        else if(type == SearchRecordPayload::type)
          contents.searches.add(SearchLog::read(reader));
      Results results(options.json);
      const Here here = locate(options.file, reader.header());
      print(results, options.file, reader, contents, here);
      results.write(json(options.file, reader, contents, here));
      return CommandLine::done;
    }
    catch(const MatchLogError& error)
    {
      std::cerr << error.what() << "\n";
      return CommandLine::badInput;
    }
  }

  CommandLine::Run declare(CLI::App& app)
  {
    auto options = std::make_shared<Options>();
    CommandLine::describe(app, description);
    app.require_subcommand(1);
    CLI::App* infoCommand = app.add_subcommand("info", "print the summary of a match log");
    infoCommand->add_option("FILE", options->file, "the match log")->required();
    CommonOptions::addJson(*infoCommand, options->json);
    return [options](const std::vector<std::string>&) { return info(*options); };
  }
}

MCSDA_COMMAND(log, "log", "print the summary of a match log (log info)", declare);
