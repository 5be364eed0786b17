/**
 * @file Apps/Commands/Progress.h
 *
 * The progress line of a command on stderr: drawn, and redrawn in place, only on a terminal and
 * unless --quiet; into a file or a pipe nothing is written. The environment variable
 * MCSDA_PROGRESS_PREFIX is put before every line (Make/experiment names its stage there, so
 * that the stages of a pipeline read as one display).
 */

#pragma once

#include <string>

class Progress
{
public:
  explicit Progress(bool quiet);

  /** Ends the line if one was drawn. */
  ~Progress();

  /** Whether lines are drawn. */
  bool shown() const { return drawn; }

  /** Replaces the line with text. */
  void show(const std::string& text);

  /** Ends the line (the next show starts a new one). */
  void finish();

private:
  bool drawn;
  bool open = false;
  std::string prefix;
};
