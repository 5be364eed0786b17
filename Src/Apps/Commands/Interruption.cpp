/**
 * @file Apps/Commands/Interruption.cpp
 */

#include "Interruption.h"
#include <csignal>

namespace
{
  volatile std::sig_atomic_t signalled = 0;

  void onSignal(int)
  {
    signalled = 1;
  }
}

Interruption::Interruption()
{
  signalled = 0;
  previousInterrupt = std::signal(SIGINT, onSignal);
  previousTerminate = std::signal(SIGTERM, onSignal);
}

Interruption::~Interruption()
{
  std::signal(SIGINT, previousInterrupt);
  std::signal(SIGTERM, previousTerminate);
}

bool Interruption::requested() const
{
  return signalled != 0;
}
