/**
 * @file ExtendedGameInfo.h
 *
 * This file declares a representation of the game state that adds timing information to what
 * the GameController sends: when states, set plays and penalties began and ended.
 */

#pragma once

#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Streams/AutoStreamable.h"

STREAMABLE(ExtendedGameInfo,
{,
  (unsigned)(0) timeWhenLastSearchedBall, /**< When the robot last searched for the ball (in ms). */
  (int)(0) timeSinceLastPenaltyEnded, /**< Time since the last penalty ended, 0 while penalized (in ms). */
  (unsigned)(0) timeWhenLastReadyStarted, /**< When the last ready state began (in ms). */
  (int)(0) timeSinceReadyStarted, /**< Time since the current ready state began, 0 if not ready (in ms). */
  (unsigned)(0) timeWhenLastSetStarted, /**< When the last set state began (in ms). */
  (int)(0) timeSinceSetStarted, /**< Time since the current set state began, 0 if not set (in ms). */
  (unsigned)(0) timeWhenLastPlayingStarted, /**< When the last playing state began (in ms). */
  (int)(0) timeSincePlayingStarted, /**< Time since the current playing state began, 0 if not playing (in ms). */
  (unsigned)(0) timeWhenLastFreeKickStarted, /**< When the last free kick began (in ms). */
  (int)(0) timeSinceFreeKickStarted, /**< Time since the last free kick began (in ms). */
  (unsigned)(0) timeWhenLastFreeKickEnded, /**< When the last free kick ended (in ms). */
  (int)(0) timeSinceLastFreeKickEnded, /**< Time since the last free kick ended (in ms). */
  (unsigned)(0) timeWhenLastCalibrationStarted, /**< When the robot last entered the calibration mode (in ms). */
  (int)(0) timeSinceLastCalibrationStarted, /**< Time since the calibration began (in ms). */

  (uint8_t)(STATE_INITIAL) gameStateLastFrame, /**< The game state in the previous frame. */
  (uint8_t)(GAME_PHASE_NORMAL) gamePhaseLastFrame, /**< The game phase in the previous frame. */
  (uint8_t)(SET_PLAY_NONE) setPlayLastFrame, /**< The set play in the previous frame. */
  (uint8_t)(PENALTY_NONE) penaltyLastFrame, /**< The own penalty in the previous frame. */
  (uint8_t)(STATE_INITIAL) gameStateBeforeCurrent, /**< The game state before the current one. */
  (uint8_t)(GAME_PHASE_NORMAL) gamePhaseBeforeCurrent, /**< The game phase before the current one. */

  (bool)(false) didNotHearWhistleThisTime, /**< Playing began without a whistle being heard. */
  (bool)(false) walkingInFromSidelines, /**< In ready: the robots entered the field from the sidelines. */
  (bool)(false) startingCalibration, /**< The calibration mode has just begun. */
  (bool)(false) returnFromGameControllerPenalty, /**< The GameController has just ended the robot's penalty. */
  (bool)(false) returnFromManualPenalty, /**< A manual penalty has just ended. */
  (bool)(false) manuallyPlaced, /**< The referee placed the robot at its kick-off position in set. */
});
