/**
 * @file Apps/Commands/TrainCommand.cpp
 *
 * mcsda train: imitation of the demonstrations, then N iterations of MCSDA, with a checkpoint
 * after every iteration (resumed automatically) and policy files at chosen iterations.
 */

#include "CommandLine.h"
#include "Learning/Policy/PolicyFile.h"
#include "Learning/Training/MCSDAParametersFile.h"
#include "Learning/Training/MCSDATrainer.h"
#include "Learning/Training/Rollouts/RolloutBackend.h"
#include "Platform/File.h"
#include "Simulation/Scene/SceneLoader.h"
#include "Tools/Streams/InStreams.h"
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
  std::string joinedBackendNames()
  {
    std::string names;
    for(const std::string& name : RolloutBackends::names())
      names += (names.empty() ? "" : ", ") + name;
    return names;
  }

  const char* const usage =
    "Usage: mcsda train [--demonstrations FILE] [--work DIR] [--policies DIR] [--save LIST]\n"
    "                   [--iterations N] [--simulations K] [--horizon H] [--steps T]\n"
    "                   [--backend simplified|fullSimulator] [--seed S] [--threads T]\n"
    "                   [--log DIR] [--log-every N] [--parameters FILE] [--config DIR]\n"
    "                   [--fresh] [--quiet]\n\n"
    "Monte Carlo Search with Data Aggregation (Algorithm 1 of the paper): learns the imitation policy\n"
    "from the demonstrations (iteration 0), then in each of N iterations plays a roll-in of T decision\n"
    "steps with the current policy (the learner team against the expert team), evaluates every feasible\n"
    "action in each step by K rollouts of H steps, labels the step with the best action, aggregates\n"
    "and retrains. Parameters come from Config/Learning/mcsda.cfg; the options override them.\n"
    "  --demonstrations FILE  from mcsda collect (default demonstrations.dat); the imitation set is\n"
    "                    'demonstrations' of them (mcsda.cfg, default 2000), drawn with the seed\n"
    "  --work DIR        checkpoint.dat after every iteration, and at the end dataset.dat and\n"
    "                    policy.cfg (default mcsda-training); an existing checkpoint is resumed\n"
    "  --fresh           start again even if DIR has a checkpoint (it is replaced)\n"
    "  --policies DIR    where the policies of the --save iterations go (default CONFIG/Policies):\n"
    "                    mcsdaImitation.cfg (iteration 0) and mcsdaIteration<i>.cfg\n"
    "  --save LIST       iterations to save, comma-separated (default 0,100,200,300,400,500)\n"
    "  --iterations N    N (default 500)         --simulations K  K (default 8)\n"
    "  --horizon H       H (default 3)           --steps T        T (default 10)\n"
    "  --backend B       rollout back-end: simplified (default) or fullSimulator\n"
    "  --seed S          default 1; the same seed and inputs give the same policy\n"
    "  --threads T       rollouts run on T threads (default 2); the result does not depend on it\n"
    "  --parameters FILE default CONFIG/Learning/mcsda.cfg\n"
    "  --log DIR         record roll-ins as match logs DIR/iteration<i>.log with the Monte Carlo\n"
    "                    search of every labelled step (each action's value and its K rollouts);\n"
    "                    mcsda render shows them; the training is the same with or without\n"
    "  --log-every N     record iterations 1, 1+N, 1+2N, ... (default 1: all)\n"
    "Ctrl-C stops after the current iteration's checkpoint (exit code 130); run the same command\n"
    "again to resume. Exit code 2 for bad input (file:line or byte-offset messages).\n";

  volatile std::sig_atomic_t interrupted = 0;

  void onInterrupt(int)
  {
    interrupted = 1;
  }

  bool parseList(const std::string& text, std::set<int>& values)
  {
    values.clear();
    std::stringstream stream(text);
    std::string item;
    while(std::getline(stream, item, ','))
    {
      long long value = 0;
      if(!CommandLine::parseInteger(item, value) || value < 0)
        return false;
      values.insert(static_cast<int>(value));
    }
    return !values.empty();
  }

  std::string policyName(int iteration)
  {
    return iteration == 0 ? std::string("mcsdaImitation.cfg") : "mcsdaIteration" + std::to_string(iteration) + ".cfg";
  }

  int run(const std::vector<std::string>& arguments)
  {
    if(CommandLine::wantsHelp(arguments))
    {
      std::cout << usage;
      return 0;
    }
    std::string demonstrations = "demonstrations.dat", work = "mcsda-training", policies, config, parametersFile, logs;
    long long logEvery = 1;
    std::set<int> save = {0, 100, 200, 300, 400, 500};
    long long iterations = -1, simulations = -1, horizon = -1, steps = -1, seed = 1, threads = 2;
    std::string backend;
    bool fresh = false, quiet = false;
    for(std::size_t i = 0; i < arguments.size(); ++i)
    {
      const std::string& option = arguments[i];
      if(option == "--fresh" || option == "--quiet")
      {
        (option == "--fresh" ? fresh : quiet) = true;
        continue;
      }
      const std::string value = i + 1 < arguments.size() ? arguments[++i] : std::string();
      long long n = 0;
      if(option == "--iterations" && CommandLine::parseInteger(value, n) && n >= 0)
        iterations = n;
      else if(option == "--simulations" && CommandLine::parseInteger(value, n) && n >= 1)
        simulations = n;
      else if(option == "--horizon" && CommandLine::parseInteger(value, n) && n >= 1)
        horizon = n;
      else if(option == "--steps" && CommandLine::parseInteger(value, n) && n >= 1)
        steps = n;
      else if(option == "--seed" && CommandLine::parseInteger(value, n) && n >= 0)
        seed = n;
      else if(option == "--threads" && CommandLine::parseInteger(value, n) && n >= 1 && n <= 64)
        threads = n;
      else if(option == "--log-every" && CommandLine::parseInteger(value, n) && n >= 1)
        logEvery = n;
      else if(option == "--log" && !value.empty())
        logs = value;
      else if(option == "--backend" && !value.empty())
        backend = value;
      else if(option == "--save" && parseList(value, save))
        continue;
      else if(option == "--demonstrations" && !value.empty())
        demonstrations = value;
      else if(option == "--work" && !value.empty())
        work = value;
      else if(option == "--policies" && !value.empty())
        policies = value;
      else if(option == "--parameters" && !value.empty())
        parametersFile = value;
      else if(option == "--config" && !value.empty())
        config = value;
      else
      {
        std::cerr << "mcsda train: " << (option.rfind("--", 0) == 0 && value.empty() ? "option '" + option + "' needs a value or is unknown" : "bad option '" + option + " " + value + "'")
                  << " (see mcsda train --help)\n";
        return CommandLine::badInput;
      }
    }
    const std::string configDirectory = CommandLine::configDirectory(config);
    if(parametersFile.empty())
      parametersFile = configDirectory + "/Learning/mcsda.cfg";
    if(policies.empty())
      policies = configDirectory + "/Policies";

    return CommandLine::runLoading("mcsda train", [&]() -> int {
      MCSDAParameters parameters;
      if(!readMCSDAParameters(configDirectory, parametersFile, parameters))
      {
        std::cerr << parametersFile << ": cannot read the training parameters\n";
        return CommandLine::badInput;
      }
      if(iterations >= 0)
        parameters.iterations = static_cast<int>(iterations);
      if(simulations > 0)
        parameters.simulations = static_cast<int>(simulations);
      if(horizon > 0)
        parameters.horizon = static_cast<int>(horizon);
      if(steps > 0)
        parameters.rollInSteps = static_cast<int>(steps);
      if(!backend.empty())
        parameters.backend = backend;
      if(!RolloutBackends::exists(parameters.backend))
      {
        std::cerr << "mcsda train: unknown rollout back-end '" << parameters.backend << "' (there are: " << joinedBackendNames() << ")\n";
        return CommandLine::badInput;
      }
      if(parameters.iterations < 0 || parameters.simulations < 1 || parameters.horizon < 1 || parameters.rollInSteps < 1)
      {
        std::cerr << parametersFile << ": iterations must be >= 0; simulations, horizon and rollInSteps >= 1\n";
        return CommandLine::badInput;
      }
      const std::string missing = CommandLine::missingScenario(configDirectory, {parameters.learnerScenario, parameters.opponentScenario});
      if(!missing.empty())
      {
        std::cerr << "mcsda train: no scenario '" << missing << "' in " << configDirectory << "/Scenarios\n";
        return CommandLine::badInput;
      }
      for(const std::string& folder : {work, policies, logs})
        if(!folder.empty() && mkdir(folder.c_str(), 0777) != 0 && errno != EEXIST)
        {
          std::cerr << "mcsda train: cannot create the folder " << folder << "\n";
          return 1;
        }

      const std::string sceneFile = configDirectory + "/Scenes/Game5vs5.ros2";
      const SimModel model = SimModel::build(SceneLoader::load(sceneFile), configDirectory);
      std::unique_ptr<MCSDATrainer> created;
      try
      {
        created = std::make_unique<MCSDATrainer>(model, configDirectory, parameters, static_cast<std::uint64_t>(seed), static_cast<int>(threads));
      }
      catch(const std::invalid_argument& error)
      {
        std::cerr << parametersFile << ": " << error.what() << "\n";
        return CommandLine::badInput;
      }
      MCSDATrainer& trainer = *created;
      const std::string checkpointFile = work + "/checkpoint.dat";
      const auto savePolicy = [&](const MCSDATrainer& t) {
        if(save.count(t.iteration()))
          PolicyFile::write(policies + "/" + policyName(t.iteration()), t.policy());
      };
      if(!fresh && File::exists(checkpointFile))
      {
        try
        {
          trainer.resume(TrainerCheckpointFile::read(checkpointFile));
        }
        catch(const DatasetError& error)
        {
          std::cerr << error.what() << "\n";
          return CommandLine::badInput;
        }
        catch(const std::runtime_error& error)
        {
          std::cerr << checkpointFile << ": " << error.what() << " (use --fresh to start again)\n";
          return CommandLine::badInput;
        }
        if(!quiet)
          std::fprintf(stderr, "resuming %s after iteration %d (%zu samples)\n", checkpointFile.c_str(), trainer.iteration(), trainer.dataset().size());
      }
      else
      {
        std::vector<DefenderSample> samples;
        try
        {
          samples = DefenderDataset::read(demonstrations);
        }
        catch(const DatasetError& error)
        {
          std::cerr << error.what() << "\n";
          return CommandLine::badInput;
        }
        if(samples.empty())
        {
          std::cerr << demonstrations << ": no demonstrations to imitate\n";
          return CommandLine::badInput;
        }
        trainer.start(samples);
        // The policy before the checkpoint: a checkpointed iteration's policy is always saved.
        savePolicy(trainer);
        TrainerCheckpointFile::write(checkpointFile, trainer.checkpoint());
      }

      interrupted = 0;
      const auto previous = std::signal(SIGINT, onInterrupt);
      const auto start = std::chrono::steady_clock::now();
      const int first = trainer.iteration();
      const bool terminal = isatty(STDERR_FILENO);
      int logged = 0;
      while(trainer.iteration() < parameters.iterations && !interrupted)
      {
        const int next = trainer.iteration() + 1;
        if(!logs.empty() && (next - 1) % logEvery == 0)
        {
          const MCSDATrainer::RollInLog log = {logs + "/iteration" + std::to_string(next) + ".log", sceneFile,
            "mcsda train: roll-in of iteration " + std::to_string(next) + ", seed " + std::to_string(seed)};
          trainer.iterate(&log);
          ++logged;
        }
        else
          trainer.iterate();
        savePolicy(trainer);
        TrainerCheckpointFile::write(checkpointFile, trainer.checkpoint());
        const int done = trainer.iteration() - first, left = parameters.iterations - trainer.iteration();
        if(!quiet && (terminal || left == 0 || trainer.iteration() % 50 == 0))
        {
          const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          std::fprintf(stderr, "%siteration %d/%d  dataset %zu  mean V(s,a*) %.3f  %.1f s  ETA %.0f s%s", terminal ? "\r" : "", trainer.iteration(), parameters.iterations,
            trainer.dataset().size(), trainer.checkpoint().meanValues.back(), elapsed, elapsed / done * left, terminal ? "   " : "\n");
        }
      }
      std::signal(SIGINT, previous);
      if(!quiet && terminal)
        std::fprintf(stderr, "\n");
      if(interrupted)
      {
        std::cerr << "mcsda train: interrupted after iteration " << trainer.iteration() << "; " << checkpointFile << " holds it, run the same command again to resume\n";
        return 130;
      }
      DefenderDataset::write(work + "/dataset.dat", trainer.dataset());
      PolicyFile::write(work + "/policy.cfg", trainer.policy());
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("%d iterations (%d this run) in %.1f s; %zu samples; policy: %s\n", trainer.iteration(), trainer.iteration() - first, seconds, trainer.dataset().size(),
        trainer.policy().name.c_str());
      const MCSDATrainer::Timings& timings = trainer.timings();
      std::printf("time of this run's iterations: roll-in %.1f s, rollouts %.1f s, retraining %.1f s\n", timings.rollIn, timings.rollouts, timings.retraining);
      std::printf("wrote %s/policy.cfg, %s/dataset.dat", work.c_str(), work.c_str());
      for(const int iteration : save)
        if(iteration <= trainer.iteration())
          std::printf(", %s/%s", policies.c_str(), policyName(iteration).c_str());
      if(logged)
        std::printf(", %d roll-in logs in %s", logged, logs.c_str());
      std::printf("\n");
      return 0;
    });
  }
}

MCSDA_COMMAND(train, "train", "imitation of the demonstrations, then Monte Carlo search with data aggregation", usage, run);
