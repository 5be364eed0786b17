/**
 * @file ConfigFileFuzzer.cpp
 *
 * libFuzzer target for the .cfg reader (InMapFile, InMapString and the streamables' reading):
 * the input is the text of a .cfg file, read as each of the simulator's parameter files
 * (loadSimParameters with their rules: robot.cfg, referee.cfg, perception.cfg, match.cfg) and as the trainer's
 * mcsda.cfg (readMCSDAParameters, with the defender's files from the project's Config). A
 * ConfigError is the expected answer to bad input; anything else that escapes, a crash, a
 * sanitizer report, a hang or a blow-up of memory is a finding. Built and run by Make/fuzz.
 */

#include "FuzzInput.h"
#include "Learning/Training/MCSDAParametersFile.h"
#include "Simulation/World/SimModel.h"
#include "Simulation/World/SimParameters.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Tools/Global.h"
#include "Tools/Settings.h"
#include "Tools/Streams/ParameterRules.h"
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

  /** The project's field, for the rules of the referee's placements. */
  const FieldDimensions& projectField()
  {
    static const FieldDimensions field = [] {
      Settings settings;
      const std::string config = MCSDA_SOURCE_DIR "/Config";
      Global::Scope scope(settings, config);
      FieldDimensions dimensions;
      dimensions.load();
      return dimensions;
    }();
    return field;
  }

  /** Reads the input as the parameters and checks their rules as SimModel does. */
  template<typename Parameters, typename... Context> void readSimParameters(const std::string& configDirectory, const std::string& name, const Context&... context)
  {
    attempt(name, [&] {
      Parameters parameters;
      loadSimParameters(parameters, configDirectory, "input.cfg", [&](ParameterRules& rules) { SimParameterRules::check(rules, parameters, context...); });
    });
  }
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  // One file, read as each of them (loadSimParameters finds it as CONFIG/Simulation/input.cfg).
  const std::string file = FuzzInput::file(FuzzInput::text(data, size), "Simulation/input.cfg");
  const std::string configDirectory = std::filesystem::path(file).parent_path().parent_path().string();
  readSimParameters<SimRobotParameters>(configDirectory, "robot.cfg");
  readSimParameters<SimRefereeParameters>(configDirectory, "referee.cfg", projectField());
  readSimParameters<SimPerceptionParameters>(configDirectory, "perception.cfg");
  readSimParameters<SimMatchParameters>(configDirectory, "match.cfg");
  attempt("mcsda.cfg", [&] {
    MCSDAParameters parameters;
    readMCSDAParameters(MCSDA_SOURCE_DIR "/Config", file, parameters);
  });
  return 0;
}
