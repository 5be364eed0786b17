/**
 * @file Rendering/Mp4FastStart.h
 *
 * Moves an MP4's index (the 'moov' box) in front of its media data, as FFmpeg's "faststart"
 * does, so that a browser can start playing a video while it is still loading. The chunk
 * offsets in the index ('stco', 'co64') are moved along. OpenCV's VideoWriter writes the index
 * at the end and has no option for this.
 */

#pragma once

#include <string>

namespace Mp4FastStart
{
  /**
   * Rewrites from into to with the index first ('ftyp' first, then 'moov', then the other boxes
   * in their order). Returns false (and writes nothing) if from is not an MP4 this understands
   * or its index already comes first; throws std::runtime_error if a file cannot be read or written.
   */
  bool rewrite(const std::string& from, const std::string& to);
}
