/**
 * @file SceneParserFuzzer.cpp
 *
 * libFuzzer target for the scene loader: the input bytes are the content of "main.ros2",
 * read through an in-memory file reader (every other path, includes among them, is missing).
 * A SceneError is the expected answer to bad input; anything else that escapes the loader,
 * a crash, a sanitizer report, a hang or a blow-up of memory is a finding.
 * Built and run by Make/fuzz.
 */

#include "FuzzInput.h"
#include "Simulation/Scene/SceneError.h"
#include "Simulation/Scene/SceneLoader.h"
#include <optional>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string content = FuzzInput::text(data, size);
  const SceneSource::FileReader reader = [&content](const std::string& path) -> std::optional<std::string> {
    if(path == "main.ros2")
      return content;
    return std::nullopt;
  };
  try
  {
    const SceneModel model = SceneLoader::load("main.ros2", reader);
    FuzzInput::report("loaded: " + std::to_string(model.objects().size()) + " objects, " + std::to_string(model.warnings().size()) + " warnings");
  }
  catch(const SceneError& error)
  {
    FuzzInput::report(std::string("SceneError: ") + error.what());
  }
  return 0;
}
