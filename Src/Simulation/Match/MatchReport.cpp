/**
 * @file Simulation/Match/MatchReport.cpp
 */

#include "MatchReport.h"
#include <algorithm>
#include <cstdio>
#include <sstream>

namespace
{
  std::string format(const char* pattern, double a = 0, double b = 0)
  {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), pattern, a, b);
    return buffer;
  }

  std::string clock(unsigned ms)
  {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%u:%02u", ms / 60000, ms / 1000 % 60);
    return buffer;
  }

  std::string escaped(const std::string& text)
  {
    std::string result;
    for(const char c : text)
    {
      if(c == '"' || c == '\\')
        result += '\\';
      if(static_cast<unsigned char>(c) >= 0x20)
        result += c;
    }
    return result;
  }
}

std::string MatchReport::table(const Match& match)
{
  const SimModel& model = match.model();
  const MatchStatistics& stats = match.statistics();
  const WorldState& state = match.state();
  const double playing = std::max(1u, stats.playingTime());
  std::ostringstream out;
  out << "match: seed " << match.setup().seed << ", " << match.setup().scenarios[0] << " vs " << match.setup().scenarios[1] << ", "
      << clock(stats.playingTime()) << " played, " << match.frames() << " behaviour frames\n";
  out << "score: " << state.game.score[0] << " : " << state.game.score[1] << "\n\n";
  out << "team                 goals  shots  possession  touches  interceptions\n";
  for(int team = 0; team < 2; ++team)
  {
    const TeamStatistics& t = stats.teams()[team];
    const std::string name = std::string(team == 0 ? "first" : "second") + " (" + match.setup().scenarios[team] + ")";
    char line[160];
    std::snprintf(line, sizeof(line), "%-20s %5d  %5d  %9.1f%%  %7d  %13d\n", name.c_str(), t.goals, t.shots, 100.0 * t.possession / playing, t.touches, t.interceptions);
    out << line;
  }
  out << "\nplayer      goals  shots  kicks  touches  interceptions  falls  penalties  reward\n";
  for(std::size_t i = 0; i < stats.players().size(); ++i)
  {
    const PlayerStatistics& p = stats.players()[i];
    const std::string reward = p.rewardSamples ? format("%.3f", p.averageReward()) : std::string("-");
    char line[160];
    std::snprintf(line, sizeof(line), "%-10s %6d %6d %6d %8d %14d %6d %10d  %6s%s\n", model.robots[i].name.c_str(), p.goals, p.shots, p.kicks, p.touches, p.interceptions, p.falls,
      p.penalties, reward.c_str(), p.number == model.match.defenderNumber ? "  (defender)" : "");
    out << line;
  }
  return out.str();
}

std::string MatchReport::json(const Match& match)
{
  const SimModel& model = match.model();
  const MatchStatistics& stats = match.statistics();
  const WorldState& state = match.state();
  std::ostringstream out;
  out << "{\n  \"seed\": " << match.setup().seed << ",\n  \"scene\": \"" << escaped(match.setup().scene) << "\",\n  \"scenarios\": [\"" << escaped(match.setup().scenarios[0])
      << "\", \"" << escaped(match.setup().scenarios[1]) << "\"],\n  \"playingTime\": " << stats.playingTime() << ",\n  \"frames\": " << match.frames()
      << ",\n  \"score\": [" << state.game.score[0] << ", " << state.game.score[1] << "],\n  \"teams\": [";
  for(int team = 0; team < 2; ++team)
  {
    const TeamStatistics& t = stats.teams()[team];
    out << (team ? ", " : "") << "{\"goals\": " << t.goals << ", \"shots\": " << t.shots << ", \"possession\": " << t.possession << ", \"touches\": " << t.touches
        << ", \"interceptions\": " << t.interceptions << "}";
  }
  out << "],\n  \"players\": [\n";
  for(std::size_t i = 0; i < stats.players().size(); ++i)
  {
    const PlayerStatistics& p = stats.players()[i];
    out << "    {\"name\": \"" << escaped(model.robots[i].name) << "\", \"team\": " << p.team << ", \"number\": " << p.number << ", \"goals\": " << p.goals << ", \"shots\": " << p.shots
        << ", \"kicks\": " << p.kicks << ", \"touches\": " << p.touches << ", \"interceptions\": " << p.interceptions << ", \"falls\": " << p.falls << ", \"penalties\": " << p.penalties
        << ", \"reward\": " << (p.rewardSamples ? format("%.6f", p.averageReward()) : std::string("null")) << ", \"rewardSamples\": " << p.rewardSamples << "}"
        << (i + 1 < stats.players().size() ? ",\n" : "\n");
  }
  out << "  ]\n}\n";
  return out.str();
}
