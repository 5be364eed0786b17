/**
 * @file Apps/Commands/Interruption.cpp
 */

#include "Interruption.h"
#include "CommandLine.h"
#include "Platform/OutputFile.h"
#include <atomic>
#include <csignal>
#include <cstring>
#include <unistd.h>

namespace
{
  volatile std::sig_atomic_t signalled = 0; /**< The signal noted while polled, 0 if none */
  std::atomic<int> polling{0}; /**< The Interruption objects alive */
  char messages[2][200]; /**< For SIGINT and SIGTERM, made before a signal can come, since the handler may not allocate */
  std::atomic<bool> installed{false};

  const char* nameOf(int signal)
  {
    return signal == SIGTERM ? "SIGTERM" : "SIGINT";
  }

  void compose(char* message, std::size_t size, const char* command, int signal)
  {
    message[0] = '\0';
    for(const char* part : {command, ": interrupted (", nameOf(signal), "); no partial file left\n"})
      std::strncat(message, part, size - std::strlen(message) - 1);
  }

  /** Only async-signal-safe calls: unlink, write, _exit. */
  void onSignal(int signal)
  {
    if(polling > 0 && signalled == 0)
    {
      signalled = signal;
      return;
    }
    OutputTemporaries::remove();
    const char* message = messages[signal == SIGTERM ? 1 : 0];
    const ssize_t ignored = ::write(STDERR_FILENO, message, std::strlen(message));
    static_cast<void>(ignored);
    ::_exit(Interruption::exitCode(signal));
  }
}

Interruption::Interruption()
{
  if(!installed)
    catchSignals("mcsda");
  signalled = 0;
  ++polling;
}

Interruption::~Interruption()
{
  --polling;
}

bool Interruption::requested() const
{
  return signalled != 0;
}

int Interruption::exitCode() const
{
  return exitCode(signalled ? static_cast<int>(signalled) : SIGINT);
}

const char* Interruption::signalName() const
{
  return nameOf(signalled ? static_cast<int>(signalled) : SIGINT);
}

void Interruption::catchSignals(const char* command)
{
  compose(messages[0], sizeof(messages[0]), command, SIGINT);
  compose(messages[1], sizeof(messages[1]), command, SIGTERM);
  installed = true;
  struct sigaction action = {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  // A signal ignored when the program started (nohup, a background job) stays ignored, as the
  // shell's convention asks.
  for(const int signal : {SIGINT, SIGTERM})
  {
    struct sigaction previous = {};
    if(sigaction(signal, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN)
      continue;
    sigaction(signal, &action, nullptr);
  }
}

int Interruption::exitCode(int signal)
{
  return signal == SIGTERM ? CommandLine::terminated : CommandLine::interrupted;
}
