/**
 * @file Apps/Commands/Progress.cpp
 */

#include "Progress.h"
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

Progress::Progress(bool quiet) : drawn(!quiet && isatty(STDERR_FILENO))
{
  if(const char* text = std::getenv("MCSDA_PROGRESS_PREFIX"))
    prefix = text;
}

Progress::~Progress()
{
  finish();
}

void Progress::show(const std::string& text)
{
  if(!drawn)
    return;
  std::fprintf(stderr, "\r%s%s\033[K", prefix.c_str(), text.c_str());
  std::fflush(stderr);
  open = true;
}

void Progress::finish()
{
  if(open)
    std::fprintf(stderr, "\n");
  open = false;
}
