/**
 * @file SceneParserFuzzer.cpp
 *
 * libFuzzer target for the scene loader: the input bytes are the content of "main.ros2",
 * read through an in-memory file reader (every other path, includes among them, is missing).
 * A SceneError is the expected answer to bad input; anything else that escapes the loader,
 * a crash, a sanitizer report, a hang or a blow-up of memory is a finding.
 * Built and run by Make/fuzz. With SCENE_FUZZ_PRINT set in the environment, the outcome of
 * each input is printed (to check the seeds: SCENE_FUZZ_PRINT=1 SceneParserFuzzer FILE...).
 */

#include "Simulation/Scene/SceneError.h"
#include "Simulation/Scene/SceneLoader.h"
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string content(reinterpret_cast<const char*>(data), size);
  const SceneSource::FileReader reader = [&content](const std::string& path) -> std::optional<std::string> {
    if(path == "main.ros2")
      return content;
    return std::nullopt;
  };
  static const bool print = std::getenv("SCENE_FUZZ_PRINT") != nullptr;
  try
  {
    const SceneModel model = SceneLoader::load("main.ros2", reader);
    if(print)
      std::fprintf(stderr, "loaded: %zu objects, %zu warnings\n", model.objects().size(), model.warnings().size());
  }
  catch(const SceneError& error)
  {
    if(print)
      std::fprintf(stderr, "SceneError: %s\n", error.what());
  }
  return 0;
}
