/**
 * @file Apps/Commands/Interruption.h
 *
 * Ctrl-C (SIGINT) and SIGTERM while a command runs: they only set a flag that the command's loop
 * polls, so that it can stop cleanly (exit code CommandLine::interrupted).
 */

#pragma once

class Interruption
{
public:
  /** Catches the signals until destroyed (the previous handlers are restored then). */
  Interruption();
  ~Interruption();
  Interruption(const Interruption&) = delete;
  Interruption& operator=(const Interruption&) = delete;

  /** Whether a signal came since construction. */
  bool requested() const;

private:
  void (*previousInterrupt)(int);
  void (*previousTerminate)(int);
};
