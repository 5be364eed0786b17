/**
 * @file Apps/Commands/SeedsCommand.cpp
 *
 * mcsda seeds: the seed registry, CONFIG/Learning/seeds.cfg: the seeds used for collecting,
 * training or choosing parameters, and the held-out range the report evaluates on.
 */

#include "CommandLine.h"
#include "CommonOptions.h"
#include "Results.h"
#include "Learning/Evaluation/SeedRegistry.h"
#include <memory>

namespace
{
  struct Options
  {
    std::string config, json;
  };

  nlohmann::json json(const SeedRange& seeds)
  {
    return {{"first", seeds.first}, {"last", seeds.last}, {"use", seeds.use}};
  }

  int run(const Options& options)
  {
    const std::string file = CommonOptions::configDirectory(options.config) + "/Learning/seeds.cfg";
    const SeedRegistry registry = SeedRegistry::read(file);
    Results results(options.json);
    results.text() << file << ":\nused:\n";
    nlohmann::json used = nlohmann::json::array();
    for(const SeedRange& seeds : registry.used)
    {
      results.print("  %llu-%llu  %s\n", static_cast<unsigned long long>(seeds.first), static_cast<unsigned long long>(seeds.last), seeds.use.c_str());
      used.push_back(json(seeds));
    }
    for(const std::uint64_t seed : registry.training.seeds)
      results.print("  training seed %llu and its roll-in matches' seeds of iterations 1-%d  %s\n", static_cast<unsigned long long>(seed), registry.training.iterations,
        registry.training.use.c_str());
    results.print("held out: %s  %s\n", registry.heldOutRange().c_str(), registry.heldOut.use.c_str());
    results.write({{"file", file}, {"used", used},
      {"training", {{"seeds", registry.training.seeds}, {"iterations", registry.training.iterations}, {"use", registry.training.use}}},
      {"heldOut", {registry.heldOut.first, registry.heldOut.last}}, {"heldOutUse", registry.heldOut.use}});
    return CommandLine::done;
  }

  CommandLine::Run declare(CLI::App& app)
  {
    auto options = std::make_shared<Options>();
    CommandLine::describe(app, "Prints the seed registry CONFIG/Learning/seeds.cfg: the match seeds used for collecting, training or\n"
                               "choosing parameters, and the held-out range, chosen once, that the report evaluates on. --held-out\n"
                               "makes mcsda evaluate and mcsda match refuse the used ones (Docs/MCSDA.md, \"Held-out seeds\").\n");
    CommonOptions::addConfig(app, options->config);
    CommonOptions::addJson(app, options->json);
    return [options](const std::vector<std::string>&) { return CommandLine::runLoading("mcsda seeds", [&] { return run(*options); }); };
  }
}

MCSDA_COMMAND(seeds, "seeds", "print the seed registry: the seeds used, and the held-out ones the report evaluates on", declare);
