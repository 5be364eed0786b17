/**
 * @file Simulation/World/SimReferee.h
 *
 * The referee and GameController of a simulated match, SPL rules simplified (Docs/Simulation.md):
 * INITIAL -> READY (robots walk to their kick-off positions) -> SET (robots still standing
 * illegally are placed by the referee) -> PLAYING; a goal when the whole ball has crossed the
 * goal line between the posts, then a kick-off for the conceding team; a ball out over a
 * touch line is a kick-in, over a goal line a goal kick or a corner kick, for the team that did
 * not touch it last; during a set play the other team is kept away from the ball; robots that
 * leave the field are penalised and come back at their own half's sideline; two halves.
 */

#pragma once

#include "SimEvent.h"
#include "SimModel.h"
#include "WorldState.h"
#include <vector>

namespace SimReferee
{
  /** Puts the game into INITIAL of the first half, kick-off for kickOffTeam. */
  void start(const SimModel& model, WorldState& state, int kickOffTeam);

  /**
   * Skips INITIAL, READY and SET: the game is PLAYING at a kick-off of the current kicking team,
   * every robot at the referee's placement for its number (training roll-ins start here).
   */
  void startPlaying(const SimModel& model, WorldState& state);

  /** Applies the rules after a physics step; state.time is the end of the step. */
  void step(const SimModel& model, WorldState& state, std::vector<SimEvent>* events);

  /** Whether the whole ball is over a goal line between the posts: the scoring team (0, 1), or -1. */
  int scoringTeam(const SimModel& model, const Vector2f& ball);

  /** Whether the whole ball is outside the field lines (goals included). */
  bool isOut(const SimModel& model, const Vector2f& ball);

  /** Where the referee places the ball for a set play after it went out at `ball`: also returns the set play. */
  Vector2f restartPosition(const SimModel& model, const Vector2f& ball, int lastTouchTeam, int& setPlay, int& kickingTeam);

  /** Whether a robot's world position is legal when SET begins. */
  bool isLegalKickOffPosition(const SimModel& model, int team, bool kickingTeam, const Vector2f& position);

  /** The referee's placement for a player (world frame, facing the opponent goal). */
  Pose2f placement(const SimModel& model, int team, int number);
}
