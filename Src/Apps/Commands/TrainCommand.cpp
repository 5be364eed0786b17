/**
 * @file Apps/Commands/TrainCommand.cpp
 *
 * mcsda train: imitation of the demonstrations (or, with --init none, a policy that always
 * stands), then N iterations of MCSDA, with a checkpoint after every iteration (resumed
 * automatically) and policy files at chosen iterations.
 */

#include "CommandLine.h"
#include "Tools/Messages.h"
#include "CommonOptions.h"
#include "Interruption.h"
#include "Progress.h"
#include "Results.h"
#include "Scenarios.h"
#include "Learning/Policy/PolicyFile.h"
#include "Learning/Training/MCSDAParametersFile.h"
#include "Learning/Training/MCSDATrainer.h"
#include "Learning/Training/Rollouts/RolloutBackend.h"
#include "Platform/File.h"
#include "Simulation/Scene/SceneLoader.h"
#include <cerrno>
#include <chrono>
#include <iostream>
#include <memory>
#include <set>
#include <sys/stat.h>

namespace
{
  const char* const description =
    "Monte Carlo Search with Data Aggregation (Algorithm 1 of the paper): learns the imitation policy\n"
    "from the demonstrations (iteration 0), then in each of N iterations plays a roll-in of T decision\n"
    "steps with the current policy (the learner team against the expert team), evaluates every feasible\n"
    "action in each step by K rollouts of H steps, labels the step with the best action, aggregates and\n"
    "retrains. Parameters come from CONFIG/Learning/mcsda.cfg (or --parameters), then from the preset\n"
    "(--preset: paper is the paper's configuration, goalSide the shipped policy's); the options override\n"
    "both. The imitation set is 'demonstrations' of the demonstrations (mcsda.cfg), drawn with the seed.\n"
    "With --init none (the paper's non-initialised learner, Fig. 5) iteration 0 is a policy that always\n"
    "stands and the dataset starts empty: no demonstrations are read.\n"
    "Ctrl-C or SIGTERM stops after the current iteration's checkpoint (exit code 130 or 143); run the same command again\n"
    "to resume.\n";

  struct Options
  {
    std::string demonstrations = "demonstrations.dat", work = "mcsda-training", policies, config, parameters, preset, opponent, logs, backend, rollInStart, json;
    std::vector<int> save = {0, 100, 200, 300, 400, 500};
    int logEvery = 1, iterations = -1, simulations = -1, horizon = -1, steps = -1, threads = 2;
    float rewardBall = -1.f, rewardGoalSide = -1.f;
    std::uint64_t seed = 1;
    TrainingInit init = TrainingInit::imitation;
    bool fresh = false, quiet = false;
  };

  std::string policyName(int iteration, TrainingInit init)
  {
    return iteration == 0 && init == TrainingInit::imitation ? std::string("mcsdaImitation.cfg") : "mcsdaIteration" + std::to_string(iteration) + ".cfg";
  }

  /** The parameters of the file with the options' overrides; false (and the message printed) if they are bad. */
  bool readParameters(const Options& options, MCSDAParameters& parameters)
  {
    const std::string configDirectory = CommonOptions::configDirectory(options.config);
    if(!readMCSDAParameters(configDirectory, options.parameters, parameters))
    {
      std::cerr << Messages::unreadable(options.parameters) << "\n";
      return false;
    }
    const std::string presetProblem = options.preset.empty() ? "" : applyPreset(configDirectory, options.preset, parameters);
    if(!presetProblem.empty())
    {
      std::cerr << "mcsda train: " << presetProblem << "\n";
      return false;
    }
    if(!options.opponent.empty())
      parameters.opponentScenario = options.opponent;
    if(options.iterations >= 0)
      parameters.iterations = options.iterations;
    if(options.simulations > 0)
      parameters.simulations = options.simulations;
    if(options.horizon > 0)
      parameters.horizon = options.horizon;
    if(options.steps > 0)
      parameters.rollInSteps = options.steps;
    if(!options.backend.empty())
      parameters.backend = options.backend;
    if(!options.rollInStart.empty())
      parameters.rollInStart = options.rollInStart;
    if(options.rewardBall >= 0.f)
      parameters.reward.ballProximity = options.rewardBall;
    if(options.rewardGoalSide >= 0.f)
      parameters.reward.goalSide = options.rewardGoalSide;
    if(!RolloutBackends::exists(parameters.backend))
    {
      std::cerr << "mcsda train: unknown rollout back-end '" << parameters.backend << "' (there are: " << RolloutBackends::listed() << ")\n";
      return false;
    }
    if(parameters.iterations < 0 || parameters.simulations < 1 || parameters.horizon < 1 || parameters.rollInSteps < 1)
    {
      std::cerr << options.parameters << ": iterations must be >= 0; simulations, horizon and rollInSteps >= 1\n";
      return false;
    }
    return true;
  }

  /** Goes on from the checkpoint; false (and the message printed) if it is bad, of another training or of more iterations than asked for. */
  bool resume(MCSDATrainer& trainer, const Options& options, const MCSDAParameters& parameters, const std::string& checkpointFile)
  {
    TrainerCheckpoint checkpoint;
    try
    {
      checkpoint = TrainerCheckpointFile::read(checkpointFile);
    }
    catch(const DatasetError& error)
    {
      std::cerr << error.what() << "\n";
      return false;
    }
    const std::string otherInit = MCSDATrainer::initMismatch(checkpoint, options.init);
    if(!otherInit.empty())
    {
      std::cerr << checkpointFile << ": " << otherInit << " (use --fresh to start again)\n";
      return false;
    }
    std::vector<DefenderSample> demonstrations;
    try
    {
      if(options.init == TrainingInit::imitation)
        demonstrations = DefenderDataset::read(options.demonstrations);
    }
    catch(const std::runtime_error& error) // DatasetError or UnreadableFileError
    {
      std::cerr << "mcsda train: resuming " << checkpointFile << " needs the demonstrations it was made from (--demonstrations): " << error.what() << "\n";
      return false;
    }
    try
    {
      trainer.resume(checkpoint, demonstrations, options.demonstrations);
    }
    catch(const std::runtime_error& error)
    {
      std::cerr << checkpointFile << ": " << error.what() << " (use --fresh to start again)\n";
      return false;
    }
    if(trainer.iteration() > parameters.iterations)
    {
      std::cerr << checkpointFile << ": the training has done " << trainer.iteration() << " iterations, more than the " << parameters.iterations
                << " asked for (--iterations " << trainer.iteration() << " or more goes on with it, --fresh starts again)\n";
      return false;
    }
    if(!options.quiet)
      std::cerr << "resuming " << checkpointFile << " after iteration " << trainer.iteration() << " (" << Figures::count(static_cast<long long>(trainer.dataset().size()), "sample", "samples")
                << ")\n";
    return true;
  }

  /** Resumes the checkpoint or starts from the demonstrations; false (and the message printed) if either is bad. Adds the files written to `written`. */
  bool begin(MCSDATrainer& trainer, const Options& options, const MCSDAParameters& parameters, const std::set<int>& save, const std::string& checkpointFile,
    std::vector<std::string>& written)
  {
    if(!options.fresh && File::exists(checkpointFile))
      return resume(trainer, options, parameters, checkpointFile);
    if(options.init == TrainingInit::none)
      trainer.start();
    else
    {
      const std::vector<DefenderSample> samples = DefenderDataset::read(options.demonstrations);
      if(samples.empty())
      {
        std::cerr << options.demonstrations << ": no demonstrations to imitate\n";
        return false;
      }
      trainer.start(samples);
    }
    // The policy before the checkpoint: a checkpointed iteration's policy is always saved.
    if(save.count(trainer.iteration()))
    {
      written.push_back(options.policies + "/" + policyName(trainer.iteration(), options.init));
      PolicyFile::write(written.back(), trainer.policy());
    }
    TrainerCheckpointFile::write(checkpointFile, trainer.checkpoint());
    return true;
  }

  /** @param written The files this run wrote, in that order. */
  void report(const Options& options, const MCSDATrainer& trainer, const std::vector<std::string>& written, int first, int logged, double seconds)
  {
    Results out(options.json);
    out.print("%s (%d this run) in %s; %s; policy: %s\n", Figures::count(trainer.iteration(), "iteration", "iterations").c_str(), trainer.iteration() - first,
      Figures::seconds(seconds).c_str(), Figures::count(static_cast<long long>(trainer.dataset().size()), "sample", "samples").c_str(), trainer.policy().name.c_str());
    const MCSDATrainer::Timings& timings = trainer.timings();
    out.print("time of this run's iterations: roll-in %s, rollouts %s, retraining %s\n", Figures::seconds(timings.rollIn).c_str(), Figures::seconds(timings.rollouts).c_str(),
      Figures::seconds(timings.retraining).c_str());
    std::string list;
    for(const std::string& file : written)
      list += (list.empty() ? "" : ", ") + file;
    out.text() << "wrote " << list << (logged ? ", " + std::to_string(logged) + " roll-in " + (logged == 1 ? "log" : "logs") + " in " + options.logs : std::string()) << "\n";
    nlohmann::json iterations = nlohmann::json::array();
    const std::vector<float>& values = trainer.checkpoint().meanValues;
    for(std::size_t i = 0; i < values.size(); ++i)
      iterations.push_back({{"iteration", i + 1}, {"meanValue", values[i]}});
    out.write({{"iterations", trainer.iteration()}, {"init", TrainingInits::name(options.init)}, {"iterationsThisRun", trainer.iteration() - first}, {"seed", options.seed}, {"samples", trainer.dataset().size()},
      {"policy", trainer.policy().name}, {"wallSeconds", seconds}, {"timings", {{"rollIn", timings.rollIn}, {"rollouts", timings.rollouts}, {"retraining", timings.retraining}}},
      {"written", written}, {"rollInLogs", logged}, {"perIteration", iterations}});
  }

  /** The folders written into; false (and the message printed) if one cannot be created. */
  bool makeFolders(const Options& options)
  {
    for(const std::string& folder : {options.work, options.policies, options.logs})
      if(!folder.empty() && mkdir(folder.c_str(), 0777) != 0 && errno != EEXIST)
      {
        std::cerr << "mcsda train: cannot create the folder " << folder << "\n";
        return false;
      }
    return true;
  }

  /** One iteration, its roll-in logged if due, its policy saved if asked for (added to `written`), then the checkpoint; whether it was logged. */
  bool iterate(MCSDATrainer& trainer, const Options& options, const std::set<int>& save, const std::string& checkpointFile, const std::string& sceneFile,
    std::vector<std::string>& written)
  {
    const int next = trainer.iteration() + 1;
    const bool logged = !options.logs.empty() && (next - 1) % options.logEvery == 0;
    if(logged)
    {
      const MCSDATrainer::RollInLog log = {options.logs + "/iteration" + std::to_string(next) + ".log", sceneFile,
        "mcsda train: roll-in of iteration " + std::to_string(next) + ", seed " + std::to_string(options.seed)};
      trainer.iterate(&log);
    }
    else
      trainer.iterate();
    if(save.count(trainer.iteration()))
    {
      written.push_back(options.policies + "/" + policyName(trainer.iteration(), options.init));
      PolicyFile::write(written.back(), trainer.policy());
    }
    TrainerCheckpointFile::write(checkpointFile, trainer.checkpoint());
    return logged;
  }

  int train(Options options)
  {
    MCSDAParameters parameters;
    if(!readParameters(options, parameters))
      return CommandLine::badInput;
    const std::string configDirectory = CommonOptions::configDirectory(options.config);
    const std::string unknown = Scenarios::unknown(configDirectory, {parameters.learnerScenario, parameters.opponentScenario});
    if(!unknown.empty())
    {
      std::cerr << "mcsda train: " << unknown << "\n";
      return CommandLine::badInput;
    }
    if(!makeFolders(options))
      return CommandLine::failed;
    const std::string sceneFile = configDirectory + "/Scenes/Game5vs5.ros2";
    const SimModel model = SimModel::build(SceneLoader::load(sceneFile), configDirectory);
    std::unique_ptr<MCSDATrainer> created;
    try
    {
      created = std::make_unique<MCSDATrainer>(model, configDirectory, parameters, options.seed, options.threads, options.init);
    }
    catch(const std::invalid_argument& error)
    {
      std::cerr << options.parameters << ": " << error.what() << "\n";
      return CommandLine::badInput;
    }
    MCSDATrainer& trainer = *created;
    const std::set<int> save(options.save.begin(), options.save.end());
    const std::string checkpointFile = options.work + "/checkpoint.dat";
    std::vector<std::string> written;
    if(!begin(trainer, options, parameters, save, checkpointFile, written))
      return CommandLine::badInput;

    const Interruption interruption;
    Progress progress(options.quiet);
    const auto start = std::chrono::steady_clock::now();
    const int first = trainer.iteration();
    int logged = 0;
    while(trainer.iteration() < parameters.iterations && !interruption.requested())
    {
      logged += iterate(trainer, options, save, checkpointFile, sceneFile, written) ? 1 : 0;
      if(!progress.shown())
        continue;
      const int done = trainer.iteration() - first, left = parameters.iterations - trainer.iteration();
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      progress.show(Figures::format("iteration %d/%d  dataset %zu  mean V(s,a*) %.3f  %.1f s  ETA %.0f s", trainer.iteration(), parameters.iterations, trainer.dataset().size(),
        trainer.checkpoint().meanValues.back(), elapsed, elapsed / done * left));
    }
    progress.finish();
    if(interruption.requested())
    {
      std::cerr << "mcsda train: interrupted (" << interruption.signalName() << ") after iteration " << trainer.iteration() << "; " << checkpointFile << " holds it, run the same command again to resume\n";
      return interruption.exitCode();
    }
    written.insert(written.begin(), {options.work + "/policy.cfg", options.work + "/dataset.dat"});
    DefenderDataset::write(written[1], trainer.dataset());
    PolicyFile::write(written[0], trainer.policy());
    report(options, trainer, written, first, logged, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return CommandLine::done;
  }

  int run(Options options)
  {
    const std::string configDirectory = CommonOptions::configDirectory(options.config);
    if(options.parameters.empty())
      options.parameters = configDirectory + "/Learning/mcsda.cfg";
    if(options.policies.empty())
      options.policies = options.work;
    return CommandLine::runLoading("mcsda train", [&] { return train(options); });
  }

  CommandLine::Run declare(CLI::App& app)
  {
    auto options = std::make_shared<Options>();
    CommandLine::describe(app, description);
    app.add_option("--demonstrations", options->demonstrations, "the demonstrations, from mcsda collect (not read with --init none)")->capture_default_str()->type_name("FILE");
    app.add_option_function<std::string>(
         "--init", [options](const std::string& name) { TrainingInits::parse(name, options->init); },
         "iteration 0: imitation (the policy learned from the demonstrations) or none (a policy that always stands, an empty dataset: the paper's non-initialised learner); "
         "part of the checkpoint, a resume with the other is refused")
      ->check(CommonOptions::accepts([](const std::string& name) {
        TrainingInit init = TrainingInit::imitation;
        return TrainingInits::parse(name, init);
      },
        "imitation or none"))
      ->default_str("imitation")
      ->type_name("INIT");
    app.add_option("--work", options->work, "checkpoint.dat after every iteration, and at the end dataset.dat and policy.cfg; an existing checkpoint is resumed")
      ->capture_default_str()
      ->type_name("DIR");
    app.add_flag("--fresh", options->fresh, "start again even if DIR has a checkpoint (it is replaced)");
    app.add_option("--policies", options->policies, "where the policies of the --save iterations go (default the --work DIR; the committed ones are reproduced with --policies Config/Policies): mcsdaImitation.cfg (iteration 0; mcsdaIteration0.cfg with --init none) and mcsdaIteration<i>.cfg")
      ->type_name("DIR");
    app.add_option("--save", options->save, "iterations to save, comma-separated")->delimiter(',')->check(CommonOptions::range(0))->capture_default_str()->type_name("LIST");
    app.add_option("--iterations", options->iterations, "N, the MCSDA iterations (default mcsda.cfg's); more than a finished training in DIR has done goes on with it")->check(CommonOptions::range(0, TrainerCheckpointFile::maxIterations))->type_name("N");
    app.add_option("--simulations", options->simulations, "K, rollouts per action (default mcsda.cfg's)")->check(CommonOptions::range(1, 10000))->type_name("K");
    app.add_option("--horizon", options->horizon, "H, decision steps per rollout (default mcsda.cfg's)")->check(CommonOptions::range(1, 10000))->type_name("H");
    app.add_option("--steps", options->steps, "T, decision steps per roll-in (default mcsda.cfg's)")->check(CommonOptions::range(1, 100000))->type_name("T");
    app.add_option("--backend", options->backend, "rollout back-end: " + RolloutBackends::listed() + " (default mcsda.cfg's)")
      ->check(CommonOptions::accepts([](const std::string& name) { return RolloutBackends::exists(name); }, "a rollout back-end (" + RolloutBackends::listed() + ")"))
      ->type_name("NAME");
    app.add_option("--roll-in-start", options->rollInStart, "where each roll-in starts: warmUp (its own 0..maxWarmUp ms of play first, the paper) or snapshotBank (a copy of a snapshot from a bank refilled with the current policy every bankRefresh iterations; Docs/MCSDA.md) (default mcsda.cfg's rollInStart)")
      ->check(CLI::IsMember({std::string(RollInStarts::warmUp), std::string(RollInStarts::snapshotBank)}))
      ->type_name("HOW");
    app.add_option("--reward-ball", options->rewardBall, "the weight of the paper's reward term, nearness to the ball (default mcsda.cfg's reward.ballProximity, 1)")
      ->check(CommonOptions::range(0, 100))
      ->type_name("W");
    app.add_option("--reward-goal-side", options->rewardGoalSide, "the weight of the goal-side term, nearness to the segment from the ball to the own goal (default mcsda.cfg's reward.goalSide, 0)")
      ->check(CommonOptions::range(0, 100))
      ->type_name("W");
    CommonOptions::addSeed(app, options->seed);
    CommonOptions::addThreads(app, options->threads);
    app.add_option("--parameters", options->parameters, "the training parameters (default CONFIG/Learning/mcsda.cfg)")->type_name("FILE");
    app.add_option("--preset", options->preset,
         "a preset over the parameters: NAME is CONFIG/Learning/Presets/NAME.cfg (paper: the paper's configuration, mcsda.cfg unchanged; goalSide: the shipped policy's), or a FILE; "
         "its attributes replace mcsda.cfg's, the other options replace both")
      ->type_name("NAME");
    app.add_option("--opponent", options->opponent, "the expert team's scenario, CONFIG/Scenarios/SCENARIO (default mcsda.cfg's opponentScenario)")->type_name("SCENARIO");
    app.add_option("--log", options->logs, "record roll-ins as match logs DIR/iteration<i>.log with the Monte Carlo search of every labelled step; mcsda render shows them; the training is the same with or without")
      ->type_name("DIR");
    app.add_option("--log-every", options->logEvery, "record iterations 1, 1+N, 1+2N, ...")->check(CommonOptions::range(1, 1000000))->capture_default_str()->type_name("N");
    CommonOptions::addJson(app, options->json);
    CommonOptions::addConfig(app, options->config);
    CommonOptions::addQuiet(app, options->quiet);
    return [options](const std::vector<std::string>&) { return run(*options); };
  }
}

MCSDA_COMMAND(train, "train", "imitation of the demonstrations, then Monte Carlo search with data aggregation", declare);
