/**
 * @file Apps/Commands/BackendsCommand.cpp
 *
 * mcsda backends: the rollout back-ends compared on the same states — how often each one's label
 * agrees with the reference back-end's (fullMatch: every robot keeps thinking), and what a
 * rollout costs on each.
 */

#include "CommandLine.h"
#include "CommonOptions.h"
#include "IntervalOutput.h"
#include "PolicyStudyInputs.h"
#include "Results.h"
#include "Learning/Training/BackendComparison.h"
#include "Learning/Training/Rollouts/RolloutBackend.h"
#include <iostream>
#include <memory>

namespace
{
  struct Options
  {
    std::string config, parameters, policy, reference = "fullMatch", json;
    int iterations = 20, threads = 2;
    std::uint64_t seed = 1;
  };

  int run(const Options& options)
  {
    PolicyStudyInputs inputs;
    if(!inputs.read("mcsda backends", options.config, options.parameters, options.policy))
      return CommandLine::badInput;
    const std::string& configDirectory = inputs.configDirectory;
    MCSDAParameters& parameters = inputs.parameters;
    const std::string& policyFile = inputs.policyFile;
    const DefenderPolicy& policy = inputs.policy;
    const SimModel& model = *inputs.model;

    std::vector<std::string> backends = {options.reference};
    for(const std::string& name : RolloutBackends::names())
      if(name != options.reference)
        backends.push_back(name);
    const std::vector<BackendLabels> labels = BackendComparison::label(model, configDirectory, parameters, policy, backends, options.seed, options.iterations, options.threads);

    Results results(options.json);
    const std::size_t states = labels.front().labels.size();
    results.print("%zu states of %d roll-ins (seed %llu, policy %s), K = %d, H = %d; labels against %s's:\n", states, options.iterations,
      static_cast<unsigned long long>(options.seed), policyFile.c_str(), parameters.simulations, parameters.horizon, options.reference.c_str());
    nlohmann::json each = nlohmann::json::array();
    for(const BackendLabels& backend : labels)
    {
      std::vector<double> agrees;
      for(std::size_t s = 0; s < states; ++s)
        agrees.push_back(backend.labels[s] == labels.front().labels[s] ? 1.0 : 0.0);
      const MeanInterval agreement = PolicyEvaluation::interval(agrees, {0.0, 1.0});
      const double perRollout = backend.rollouts > 0 ? backend.seconds / static_cast<double>(backend.rollouts) : 0.0;
      results.print("  %-14s agreement %5.1f %% [%5.1f, %5.1f]   %lld rollouts, %.1f us each (wall, %d threads)\n", backend.backend.c_str(), 100.0 * agreement.mean,
        100.0 * agreement.low, 100.0 * agreement.high, backend.rollouts, 1e6 * perRollout, options.threads);
      each.push_back({{"backend", backend.backend}, {"agreement", IntervalOutput::json(agreement)}, {"rollouts", backend.rollouts}, {"seconds", backend.seconds},
        {"secondsPerRollout", perRollout}});
    }
    results.write({{"states", states}, {"iterations", options.iterations}, {"seed", options.seed}, {"policy", policyFile}, {"reference", options.reference},
      {"threads", options.threads}, {"backends", each}});
    return CommandLine::done;
  }

  CommandLine::Run declare(CLI::App& app)
  {
    auto options = std::make_shared<Options>();
    CommandLine::describe(app, "Compares the rollout back-ends on the same states: the roll-ins of N iterations of a training with\n"
                               "the seed, the learner playing one fixed policy, every state labelled by every back-end (K, H and\n"
                               "the random streams of mcsda.cfg and the training), and how often each label agrees with the\n"
                               "reference back-end's (default fullMatch, in which every robot keeps thinking), with its 95 %\n"
                               "interval; and the wall time per rollout (Docs/MCSDA.md, \"The back-ends compared\").\n");
    PolicyStudyInputs::addOptions(app, options->config, options->parameters, options->policy);
    app.add_option("--iterations", options->iterations, "N, the roll-ins whose states are labelled")->check(CommonOptions::range(1, 100000))->capture_default_str()->type_name("N");
    app.add_option("--reference", options->reference, "the back-end the others are compared with")
      ->check(CommonOptions::accepts([](const std::string& name) { return RolloutBackends::exists(name); }, "a rollout back-end (" + RolloutBackends::listed() + ")"))
      ->capture_default_str()
      ->type_name("NAME");
    CommonOptions::addSeed(app, options->seed);
    CommonOptions::addThreads(app, options->threads);
    CommonOptions::addJson(app, options->json);
    return [options](const std::vector<std::string>&) { return CommandLine::runLoading("mcsda backends", [&] { return run(*options); }); };
  }
}

MCSDA_COMMAND(backends, "backends", "compare the rollout back-ends on the same states: label agreement with fullMatch, cost per rollout", declare);
