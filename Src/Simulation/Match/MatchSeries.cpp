/**
 * @file Simulation/Match/MatchSeries.cpp
 */

#include "MatchSeries.h"
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

MatchResult MatchSeries::play(const MatchSetup& setup, const Prepare& prepare)
{
  const auto start = std::chrono::steady_clock::now();
  Match match(setup);
  if(prepare)
    prepare(match);
  MatchResult result;
  result.seed = setup.seed;
  const SimModel& model = match.model();
  const float halfLength = model.field.xPosOpponentFieldBorder, halfWidth = model.field.yPosLeftFieldBorder;
  while(match.step())
    for(int i = 0; i < match.state().robotCount; ++i)
    {
      const Vector2f& p = match.state().robots[i].pose.translation;
      result.farthestFromCentre = std::max(result.farthestFromCentre, std::max(std::abs(p.x()) / halfLength, std::abs(p.y()) / halfWidth));
    }
  result.score = match.state().game.score;
  result.teams = match.statistics().teams();
  result.players = match.statistics().players();
  for(const SimModel::Robot& robot : model.robots)
    result.names.push_back(robot.name);
  result.playingTime = match.statistics().playingTime();
  result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void MatchSeries::runInParallel(std::size_t count, int threads, const std::function<void(std::size_t)>& job)
{
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    for(std::size_t i = next++; i < count; i = next++)
      try
      {
        job(i);
      }
      catch(...)
      {
        std::lock_guard<std::mutex> lock(mutex);
        if(!failure)
          failure = std::current_exception();
        next = count;
      }
  };
  std::vector<std::thread> pool;
  for(int t = 1; t < std::max(1, threads); ++t)
    pool.emplace_back(worker);
  worker();
  for(std::thread& thread : pool)
    thread.join();
  if(failure)
    std::rethrow_exception(failure);
}

std::vector<MatchResult> MatchSeries::play(const MatchSetup& setup, const std::vector<std::uint64_t>& seeds, int threads, const std::function<void(const MatchResult&, std::size_t)>& done,
  const Prepare& prepare)
{
  std::vector<MatchResult> results(seeds.size());
  std::size_t finished = 0;
  std::mutex mutex;
  runInParallel(seeds.size(), threads, [&](std::size_t i) {
    MatchSetup one = setup;
    one.seed = seeds[i];
    results[i] = play(one, prepare);
    std::lock_guard<std::mutex> lock(mutex);
    ++finished;
    if(done)
      done(results[i], finished);
  });
  return results;
}

std::string MatchSeries::table(const MatchSetup& setup, const std::vector<MatchResult>& results)
{
  std::ostringstream out;
  char line[200];
  out << "seed    score   shots   touches   interceptions   possession   played\n";
  for(const MatchResult& r : results)
  {
    const double playing = std::max(1u, r.playingTime);
    std::snprintf(line, sizeof(line), "%-6llu %2d : %-2d %3d : %-3d %4d : %-4d %6d : %-6d %5.1f%% : %4.1f%%  %u:%02u\n", static_cast<unsigned long long>(r.seed), r.score[0], r.score[1],
      r.teams[0].shots, r.teams[1].shots, r.teams[0].touches, r.teams[1].touches, r.teams[0].interceptions, r.teams[1].interceptions, 100.0 * r.teams[0].possession / playing,
      100.0 * r.teams[1].possession / playing, r.playingTime / 60000, r.playingTime / 1000 % 60);
    out << line;
  }
  if(results.empty())
    return out.str();
  std::array<int, 2> goals = {0, 0}, wins = {0, 0};
  int draws = 0, penalties = 0, falls = 0;
  float farthest = 0.f;
  for(const MatchResult& r : results)
  {
    goals[0] += r.score[0];
    goals[1] += r.score[1];
    wins[0] += r.score[0] > r.score[1];
    wins[1] += r.score[1] > r.score[0];
    draws += r.score[0] == r.score[1];
    farthest = std::max(farthest, r.farthestFromCentre);
    for(const PlayerStatistics& player : r.players)
    {
      penalties += player.penalties;
      falls += player.falls;
    }
  }
  std::snprintf(line, sizeof(line), "\n%zu matches, %s vs %s: goals %d : %d, wins %d : %d, %d draw%s\nrobots stayed on the carpet: %s (farthest %.2f of its half size); %d penalt%s, %d fall%s\n",
    results.size(), setup.scenarios[0].c_str(), setup.scenarios[1].c_str(), goals[0], goals[1], wins[0], wins[1], draws, draws == 1 ? "" : "s", farthest <= 1.f ? "yes" : "NO", farthest,
    penalties, penalties == 1 ? "y" : "ies", falls, falls == 1 ? "" : "s");
  out << line;
  out << "\nplayer      matches with a touch   touches   kicks   goals   interceptions   reward   goal-side\n";
  const std::size_t players = results.front().players.size();
  for(std::size_t p = 0; p < players; ++p)
  {
    int touched = 0, touches = 0, kicks = 0, playerGoals = 0, interceptions = 0, samples = 0, goalSide = 0;
    double reward = 0.0;
    for(const MatchResult& r : results)
    {
      const PlayerStatistics& s = r.players[p];
      touched += s.touches > 0;
      touches += s.touches;
      kicks += s.kicks;
      playerGoals += s.goals;
      interceptions += s.interceptions;
      reward += s.rewardSum;
      samples += s.rewardSamples;
      goalSide += s.goalSideSamples;
    }
    const std::string average = samples ? std::to_string(reward / samples).substr(0, 5) : std::string("-");
    const std::string share = samples ? std::to_string(static_cast<double>(goalSide) / samples).substr(0, 4) : std::string("-");
    std::snprintf(line, sizeof(line), "%-10s %10d of %-3zu %13d %7d %7d %15d %8s %11s\n", results.front().names[p].c_str(), touched, results.size(), touches, kicks, playerGoals, interceptions,
      average.c_str(), share.c_str());
    out << line;
  }
  return out.str();
}
