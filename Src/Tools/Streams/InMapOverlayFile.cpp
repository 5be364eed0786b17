/**
 * @file Tools/Streams/InMapOverlayFile.cpp
 */

#include "InMapOverlayFile.h"

void InMapOverlayFile::beginRecord()
{
  InMapFile::beginRecord();
  ++depth;
}

void InMapOverlayFile::endRecord()
{
  --depth;
  InMapFile::endRecord();
}

bool InMapOverlayFile::beginField(const char* name)
{
  const bool keep = depth == 1 && !find(name);
  kept.push_back(keep);
  return keep ? false : InMapFile::beginField(name);
}

void InMapOverlayFile::endField()
{
  const bool keep = kept.back();
  kept.pop_back();
  if(!keep)
    InMapFile::endField();
}
