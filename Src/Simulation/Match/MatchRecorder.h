/**
 * @file Simulation/Match/MatchRecorder.h
 *
 * Writes a match log while a match is played: the header from the match's setup, after each
 * step its events, and after each step that began with a behaviour frame one frame (the game,
 * the ball, every robot's true pose, phase, penalty, requested motion, activity, MCSDA action
 * and the deepest card it played), and the additions it is given (e.g. MCSDA searches,
 * Learning/SearchLog/SearchLog.h). Closing writes the end record and moves the log to its name.
 */

#pragma once

#include "Match.h"
#include "MatchLogWriter.h"
#include <memory>
#include <string>

class MatchRecorder
{
public:
  /** Starts the log (at path + ".part"); created is free text for the header (e.g. the command line). */
  MatchRecorder(const std::string& path, const Match& match, const std::string& created);

  /** The same with a header made beforehand (e.g. naming the scene file of a match built on a loaded model). */
  MatchRecorder(const std::string& path, const MatchLogHeader& header, const Match& match);

  /** Records what the last Match::step() did. */
  void record(const Match& match);

  /** The log being written, for additions (anywhere before close()). */
  MatchLogWriter& log() { return writer; }

  /** Ends the log and gives it its name. Without close(), nothing is left under the name. */
  void close(const Match& match);

  /** The header of a match. */
  static MatchLogHeader header(const Match& match, const std::string& created);

  /** The current frame of a match. */
  static MatchLogFrame frame(const Match& match);

  /** Overwrites frame with the current frame of a match, reusing its storage (no allocation once it has held as many robots and names). */
  static void fill(const Match& match, MatchLogFrame& frame);

private:
  MatchLogWriter writer;
  MatchLogFrame current; /**< Refilled for every frame recorded */
};
