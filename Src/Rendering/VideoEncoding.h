/**
 * @file Rendering/VideoEncoding.h
 *
 * How a replay is encoded (libx264 through FFmpeg's libraries): the x264 preset and tune, the
 * constant rate factor and whether the MP4's index comes first. The defaults and the names x264
 * accepts are stated here once; mcsda render and mcsda match --video take them as options.
 */

#pragma once

#include <array>
#include <string>

struct VideoEncoding
{
  /** x264's presets, fastest first. */
  static constexpr std::array<const char*, 10> presets = {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow", "slower", "veryslow", "placebo"};

  /** x264's tunes ("" is none). */
  static constexpr std::array<const char*, 8> tunes = {"film", "animation", "grain", "stillimage", "psnr", "ssim", "fastdecode", "zerolatency"};

  std::string preset = "veryfast"; /**< Docs/Benchmarks.md, "Encoding": the size and the speed of each preset. */
  std::string tune; /**< "" is none. */
  double crf = 23.0; /**< Constant rate factor, 0 (lossless) to 51: lower is better and larger. */
  bool fastStart = true; /**< The index ('moov') in front of the media data, so that browsers play while loading. */
};
