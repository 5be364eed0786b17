/**
 * @file Simulation/Match/MatchStatistics.h
 *
 * What a match is judged by, per team and per player: goals, shots (kicks whose straight path
 * would cross the opponent's goal line between the posts, or within 250 mm of them, before the
 * ball stops), possession (playing time in which the team touched the ball last), touches
 * (a contact or kick after another robot's, or after half a second without one), interceptions
 * (a touch after the last touch was an opponent's), and each defender's average normalised
 * reward R = (D - |p_robot - p_ball|) / D, D = field diagonal, sampled every
 * rewardSamplePeriod ms of play, with where it stood (DefenderDiagnosis.h).
 */

#pragma once

#include "DefenderDiagnosis.h"
#include "Simulation/World/SimEvent.h"
#include "Simulation/World/SimModel.h"
#include "Simulation/World/WorldState.h"
#include <array>
#include <vector>

struct PlayerStatistics
{
  int team = 0;
  int number = 0;
  int goals = 0;
  int shots = 0;
  int kicks = 0;
  int touches = 0;
  int interceptions = 0;
  int falls = 0;
  int penalties = 0;
  double rewardSum = 0.0;
  int rewardSamples = 0;
  int goalSideSamples = 0; /**< Defenders, of the reward samples: those in which it was goal-side of the ball. */
  double ballGoalDistanceSum = 0.0; /**< Defenders: the sum over the reward samples of its distance to the segment from the ball to its own goal, mm. */
  DefenderDiagnosis diagnosis; /**< Defenders: where it stood, and the situations of the goals its team conceded. */

  double averageReward() const { return rewardSamples ? rewardSum / rewardSamples : 0.0; }
  /** The share of the reward samples in which the defender was within goalSideWidth of the segment from the ball to its own goal's centre. */
  double goalSideShare() const { return rewardSamples ? static_cast<double>(goalSideSamples) / rewardSamples : 0.0; }
  double averageBallGoalDistance() const { return rewardSamples ? ballGoalDistanceSum / rewardSamples : 0.0; }
};

struct TeamStatistics
{
  int goals = 0;
  int shots = 0;
  int touches = 0;
  int interceptions = 0;
  unsigned possession = 0; /**< ms */
};

class MatchStatistics
{
public:
  explicit MatchStatistics(const SimModel& model);

  /** Counts the events of a step; state is the world after the step. */
  void addEvents(const SimModel& model, const WorldState& state, const std::vector<SimEvent>& events);

  /** Accounts a step: possession and reward samples. */
  void addStep(const SimModel& model, const WorldState& state);

  const std::array<TeamStatistics, 2>& teams() const { return teamStats; }
  const std::vector<PlayerStatistics>& players() const { return playerStats; }
  unsigned playingTime() const { return playing; }

  /** A defender within this distance of the segment from the ball to the centre of its own goal is goal-side of the ball, mm. */
  static constexpr float goalSideWidth = 500.f;

  /** Whether a kick from `from` with `velocity` (world) is a shot by team (see above). */
  static bool isShot(const SimModel& model, int team, const Vector2f& from, const Vector2f& velocity);

private:
  /** Where the defender and the goalkeeper of team `team` and the ball are now, in that team's frame. */
  ConcededGoalSituation situation(const SimModel& model, const WorldState& state, int team) const;

  std::array<ConcededGoalSituation, 2> lastShotAgainst; /**< Per team: the situation at the last shot at its goal. */
  std::array<bool, 2> shotPending = {false, false}; /**< Per team: that shot is still the last thing that happened to the ball near its goal. */
  std::array<TeamStatistics, 2> teamStats;
  std::vector<PlayerStatistics> playerStats;
  int lastTouchTeam = -1;
  unsigned playing = 0;
  unsigned nextRewardSample = 0;
};
