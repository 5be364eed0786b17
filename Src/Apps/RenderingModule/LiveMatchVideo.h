/**
 * @file Apps/RenderingModule/LiveMatchVideo.h
 *
 * The replay of mcsda match --video, rendered while the match is played.
 */

#pragma once

#include "Apps/Commands/RenderingLibrary.h"

namespace LiveMatchVideo
{
  /** Loads the scene and opens the video; throws std::invalid_argument for an unknown camera. */
  std::unique_ptr<RenderingLibrary::MatchVideo> create(const RenderingLibrary::MatchVideoSettings& settings, const Match& match);
}
