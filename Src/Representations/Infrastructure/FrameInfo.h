/**
 * @file FrameInfo.h
 *
 * This file declares a representation of the time of the current frame.
 */

#pragma once

#include "Tools/Streams/AutoStreamable.h"

/**
 * @struct FrameInfo
 * The time of the data processed in the current frame.
 */
STREAMABLE(FrameInfo,
{
  /**
   * The time passed since a timestamp.
   * @param timestamp A timestamp, usually in the past (in ms).
   * @return time - timestamp (in ms), negative for a timestamp in the future.
   */
  int getTimeSince(unsigned timestamp) const,

  (unsigned)(0) time, /**< The timestamp of the current frame (in ms). */
});

inline int FrameInfo::getTimeSince(unsigned timestamp) const
{
  return static_cast<int>(time - timestamp);
}

/** The frame time of the Cognition thread (used in other threads). */
STREAMABLE_WITH_BASE(CognitionFrameInfo, FrameInfo,
{,
});
