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
    const std::string name = "team " + std::to_string(team + 1) + " (" + match.setup().scenarios[team] + ")";
    char line[160];
    std::snprintf(line, sizeof(line), "%-20s %5d  %5d  %9.1f%%  %7d  %13d\n", name.c_str(), t.goals, t.shots, 100.0 * t.possession / playing, t.touches, t.interceptions);
    out << line;
  }
  out << "\nplayer      goals  shots  kicks  touches  interceptions  falls  penalties  reward  goal-side\n";
  for(std::size_t i = 0; i < stats.players().size(); ++i)
  {
    const PlayerStatistics& p = stats.players()[i];
    const std::string reward = p.rewardSamples ? format("%.3f", p.averageReward()) : std::string("-");
    const std::string goalSide = p.rewardSamples ? format("%.2f", p.goalSideShare()) : std::string("-");
    char line[180];
    std::snprintf(line, sizeof(line), "%-10s %6d %6d %6d %8d %14d %6d %10d  %6s  %9s%s\n", model.robots[i].name.c_str(), p.goals, p.shots, p.kicks, p.touches, p.interceptions, p.falls,
      p.penalties, reward.c_str(), goalSide.c_str(), p.number == model.defenderNumber ? "  (defender)" : "");
    out << line;
  }
  return out.str();
}

nlohmann::json MatchReport::json(const Match& match)
{
  const MatchStatistics& stats = match.statistics();
  const WorldState& state = match.state();
  nlohmann::json players = nlohmann::json::array();
  for(std::size_t i = 0; i < stats.players().size(); ++i)
    players.push_back(json(stats.players()[i], match.model().robots[i].name));
  return {{"seed", match.setup().seed}, {"scene", match.setup().scene}, {"scenarios", match.setup().scenarios}, {"playingTime", stats.playingTime()}, {"frames", match.frames()},
    {"score", {state.game.score[0], state.game.score[1]}}, {"teams", {json(stats.teams()[0]), json(stats.teams()[1])}}, {"players", players}};
}

nlohmann::json MatchReport::json(const TeamStatistics& team)
{
  return {{"goals", team.goals}, {"shots", team.shots}, {"possession", team.possession}, {"touches", team.touches}, {"interceptions", team.interceptions}};
}

nlohmann::json MatchReport::json(const PlayerStatistics& player, const std::string& name)
{
  return {{"name", name}, {"team", player.team}, {"number", player.number}, {"goals", player.goals}, {"shots", player.shots}, {"kicks", player.kicks}, {"touches", player.touches},
    {"interceptions", player.interceptions}, {"falls", player.falls}, {"penalties", player.penalties},
    {"reward", player.rewardSamples ? nlohmann::json(player.averageReward()) : nlohmann::json(nullptr)}, {"rewardSamples", player.rewardSamples},
    {"goalSideShare", player.rewardSamples ? nlohmann::json(player.goalSideShare()) : nlohmann::json(nullptr)},
    {"ballGoalDistance", player.rewardSamples ? nlohmann::json(player.averageBallGoalDistance()) : nlohmann::json(nullptr)}};
}
