/**
 * @file Apps/Commands/Progress.cpp
 */

#include "Progress.h"
#include <cstdio>
#include <unistd.h>

Progress::Progress(bool quiet) : drawn(!quiet && isatty(STDERR_FILENO)) {}

Progress::~Progress()
{
  finish();
}

void Progress::show(const std::string& text)
{
  if(!drawn)
    return;
  std::fprintf(stderr, "\r%s\033[K", text.c_str());
  std::fflush(stderr);
  open = true;
}

void Progress::finish()
{
  if(open)
    std::fprintf(stderr, "\n");
  open = false;
}
