/**
 * @file Apps/Commands/ScenariosCommand.cpp
 *
 * mcsda scenarios: the scenarios of the configuration, one line each with the files in which
 * each differs from Default.
 */

#include "CommandLine.h"
#include "CommonOptions.h"
#include "Results.h"
#include "Scenarios.h"
#include <algorithm>
#include <filesystem>
#include <memory>

namespace
{
  struct Options
  {
    std::string config, json;
  };

  /** The files of a scenario folder, relative to it, sorted. */
  std::vector<std::string> files(const std::string& folder)
  {
    std::vector<std::string> names;
    for(const auto& entry : std::filesystem::recursive_directory_iterator(folder))
      if(entry.is_regular_file())
        names.push_back(std::filesystem::relative(entry.path(), folder).string());
    std::sort(names.begin(), names.end());
    return names;
  }

  int run(const Options& options)
  {
    const std::string configDirectory = CommonOptions::configDirectory(options.config);
    Results results(options.json);
    nlohmann::json json = nlohmann::json::array();
    for(const std::string& scenario : Scenarios::all(configDirectory))
    {
      const std::vector<std::string> own = files(configDirectory + "/Scenarios/" + scenario);
      if(scenario == "Default")
        results.text() << scenario << ": " << Figures::count(static_cast<long long>(own.size()), "file", "files") << ", the base of every scenario\n";
      else
        results.text() << scenario << ": " << Figures::count(static_cast<long long>(own.size()), "file", "files") << " instead of Default's (" << Figures::list(own) << ")\n";
      json.push_back({{"name", scenario}, {"files", own}});
    }
    results.write({{"configDirectory", configDirectory}, {"scenarios", json}});
    return CommandLine::done;
  }

  CommandLine::Run declare(CLI::App& app)
  {
    auto options = std::make_shared<Options>();
    CommandLine::describe(app, "Lists the scenarios of the configuration (its folders Scenarios/NAME), one line each with the files\n"
                               "in which each differs from Default. --learner and --opponent name them.\n");
    CommonOptions::addConfig(app, options->config);
    CommonOptions::addJson(app, options->json);
    return [options](const std::vector<std::string>&) { return run(*options); };
  }
}

MCSDA_COMMAND(scenarios, "scenarios", "list the scenarios of the configuration (the opponent styles and teams)", declare);
