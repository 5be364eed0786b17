/**
 * @file Apps/Commands/Interruption.h
 *
 * Ctrl-C (SIGINT) and SIGTERM, handled alike by every command. CommandLine::execute catches them
 * for the whole run of a command (catchSignals): a signal removes the temporaries of the outputs
 * being written (OutputTemporaries) and ends the process at once with exitCode(signal), so that
 * no partial file is left and the file of that name is untouched. While an Interruption object
 * exists, the first signal only sets a flag that the command's loop polls, so that it can stop
 * cleanly and say so; a second signal ends the process at once as above. A signal ignored when
 * the program started (nohup, a background job) stays ignored.
 */

#pragma once

class Interruption
{
public:
  /** From now on the first signal is only noted. */
  Interruption();
  ~Interruption();
  Interruption(const Interruption&) = delete;
  Interruption& operator=(const Interruption&) = delete;

  /** Whether a signal came since construction. */
  bool requested() const;

  /** CommandLine::interrupted or CommandLine::terminated for the signal that came. */
  int exitCode() const;

  /** "SIGINT" or "SIGTERM", for the message. */
  const char* signalName() const;

  /** Installs the handlers for a command's run; "mcsda COMMAND: interrupted (SIGINT)" is what a signal prints. */
  static void catchSignals(const char* command);

  /** 130 for SIGINT, 143 for SIGTERM: 128 plus the signal's number, as a shell reports it. */
  static int exitCode(int signal);
};
