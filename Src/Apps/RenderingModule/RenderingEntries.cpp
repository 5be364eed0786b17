/**
 * @file Apps/RenderingModule/RenderingEntries.cpp
 *
 * What the rendering module provides to the program, handed over by a static initialiser when
 * the module is loaded (or, in a binary that links it in, at start-up).
 */

#include "LiveMatchVideo.h"
#include "RenderCommand.h"

namespace
{
  const RenderingLibrary::Entries entries = {&RenderCommand::declare, &LiveMatchVideo::create};

  struct Provision
  {
    Provision() { RenderingLibrary::provide(entries); }
  };

  const Provision provision;
}
