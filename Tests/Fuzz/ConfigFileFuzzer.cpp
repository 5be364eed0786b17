/**
 * @file ConfigFileFuzzer.cpp
 *
 * libFuzzer target for the .cfg reader (InMapFile, InMapString and the streamables' reading):
 * the input is the text of a .cfg file, read as each of the simulator's parameter files
 * (loadSimParameters: robot.cfg, referee.cfg, perception.cfg, match.cfg) and as the trainer's
 * mcsda.cfg (readMCSDAParameters, with the defender's files from the project's Config). A
 * ConfigError is the expected answer to bad input; anything else that escapes, a crash, a
 * sanitizer report, a hang or a blow-up of memory is a finding. Built and run by Make/fuzz.
 */

#include "FuzzInput.h"
#include "Learning/Training/MCSDAParametersFile.h"
#include "Simulation/World/SimModel.h"
#include "Simulation/World/SimParameters.h"
#include "Tools/Streams/SimpleMap.h"
#include <filesystem>
#include <functional>

namespace
{
  /** Reads the input with read, reporting the outcome under name. */
  void attempt(const std::string& name, const std::function<void()>& read)
  {
    try
    {
      read();
      FuzzInput::report(name + ": read");
    }
    catch(const ConfigError& error)
    {
      FuzzInput::report(name + ": ConfigError: " + error.what());
    }
  }

  template<typename Parameters> void readSimParameters(const std::string& configDirectory, const std::string& text, const std::string& fileName)
  {
    FuzzInput::file(text, "Simulation/" + fileName);
    attempt(fileName, [&] {
      Parameters parameters;
      loadSimParameters(parameters, configDirectory, fileName);
    });
  }
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text = FuzzInput::text(data, size);
  const std::string mcsdaFile = FuzzInput::file(text, "Learning/mcsda.cfg");
  const std::string configDirectory = std::filesystem::path(mcsdaFile).parent_path().parent_path().string();
  readSimParameters<SimRobotParameters>(configDirectory, text, "robot.cfg");
  readSimParameters<SimRefereeParameters>(configDirectory, text, "referee.cfg");
  readSimParameters<SimPerceptionParameters>(configDirectory, text, "perception.cfg");
  readSimParameters<SimMatchParameters>(configDirectory, text, "match.cfg");
  attempt("mcsda.cfg", [&] {
    MCSDAParameters parameters;
    readMCSDAParameters(MCSDA_SOURCE_DIR "/Config", mcsdaFile, parameters);
  });
  return 0;
}
