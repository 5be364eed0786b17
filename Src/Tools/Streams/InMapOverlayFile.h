/**
 * @file Tools/Streams/InMapOverlayFile.h
 *
 * Reads a .cfg file over values read before: a top-level attribute that the file does not have
 * keeps its value; everything else is as strict as InMapFile (an unknown attribute, a wrong type,
 * a record with a missing attribute are file:line errors). Not in B-Human: the trainer's presets
 * (Config/Learning/Presets/) change some of mcsda.cfg's values with it.
 */

#pragma once

#include "Tools/Streams/InStreams.h"
#include <vector>

class InMapOverlayFile : public InMapFile
{
public:
  explicit InMapOverlayFile(const std::string& fileName) : InMapFile(fileName) {}

  void beginRecord() override;
  void endRecord() override;
  bool beginField(const char* name) override;
  void endField() override;

private:
  int depth = 0; /**< Records entered: 1 inside the file's top level. */
  std::vector<bool> kept; /**< Per field entered: whether it is a top-level attribute the file does not have. */
};
