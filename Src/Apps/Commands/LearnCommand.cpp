/**
 * @file Apps/Commands/LearnCommand.cpp
 *
 * mcsda learn: trains a classifier on a dataset and writes the exported policy, or compares the
 * classifier kinds by cross-validation.
 */

#include "CommandLine.h"
#include "CommonOptions.h"
#include "Learning/Policy/OwnGoal.h"
#include "Learning/Training/MCSDAParameters.h"
#include "Results.h"
#include "Learning/Classifiers/Classifier.h"
#include "Learning/Classifiers/CrossValidation.h"
#include "Learning/Policy/PolicyFile.h"
#include "Learning/Policy/PolicyJson.h"
#include "Learning/Policy/PolicyStatistics.h"
#include <opencv2/core.hpp>
#include <chrono>
#include <iostream>
#include <memory>

namespace
{
  const char* const description =
    "Trains a classifier (OpenCV ml) on a dataset (mcsda collect) and writes it as a policy file that\n"
    "the plugin's DefenderPolicyProvider reads (tree and forest only); prints its accuracy on the\n"
    "dataset and how often the exported policy decides as OpenCV does. With --compare, prints the\n"
    "stratified K-fold cross-validation accuracy of all four kinds instead and writes nothing.\n"
    "Docs/MCSDA.md, Classifiers, compares the kinds.\n";

  struct Options
  {
    PolicyLearnerSettings settings;
    std::string dataset, out = "mcsdaImitation.cfg", json, classifier = "tree", features = "paper", config;
    bool compare = false;
    int folds = 10;
  };

  double secondsSince(std::chrono::steady_clock::time_point start)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  int compare(const std::vector<DefenderSample>& samples, const Options& options)
  {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<ClassifierScore> scores = compareClassifiers(samples, options.folds, options.settings.seed, options.settings);
    Results out(options.json);
    out.print("%d-fold stratified cross-validation on %s (seed %llu)\n", options.folds, Figures::count(static_cast<long long>(samples.size()), "sample", "samples").c_str(),
      static_cast<unsigned long long>(options.settings.seed));
    out.print("%-8s %10s %9s %14s\n", "kind", "accuracy", "std", "train (ms)");
    nlohmann::json kinds = nlohmann::json::array();
    for(const ClassifierScore& score : scores)
    {
      out.print("%-8s %9.2f %% %7.2f %% %14.1f\n", classifierName(score.kind).c_str(), 100. * score.meanAccuracy, 100. * score.stdAccuracy, 1000. * score.trainSeconds);
      kinds.push_back({{"kind", classifierName(score.kind)}, {"meanAccuracy", score.meanAccuracy}, {"stdAccuracy", score.stdAccuracy}, {"trainSeconds", score.trainSeconds}});
    }
    const double seconds = secondsSince(start);
    out.text() << Figures::seconds(seconds) << " wall\n";
    out.write({{"dataset", options.dataset}, {"samples", samples.size()}, {"folds", options.folds}, {"seed", options.settings.seed}, {"classifiers", kinds}, {"wallSeconds", seconds}});
    return CommandLine::done;
  }

  int learn(const std::vector<DefenderSample>& samples, const Options& options)
  {
    const auto start = std::chrono::steady_clock::now();
    const Classifier classifier(samples, options.settings);
    const double seconds = secondsSince(start);
    DefenderPolicy policy = classifier.exportPolicy();
    nameLearnedPolicy(policy, samples, options.settings);
    policy.name += " of " + options.dataset;

    const std::vector<DefenderAction::Action> predicted = classifier.predict(samples);
    std::size_t agree = 0;
    for(std::size_t i = 0; i < samples.size(); ++i)
      agree += policy.decide(samples[i].features, options.settings.ownGoal) == predicted[i];
    const PolicyScore score = scorePolicy(policy, samples, options.settings.ownGoal);
    const PolicyStructure structure = policyStructure(policy);
    PolicyFile::write(options.out, policy);
    Results out(options.json);
    out.print("%s: %s, %s, max depth %d, trained in %.1f ms, written to %s\n", policy.name.c_str(), Figures::count(structure.trees, "tree", "trees").c_str(),
      Figures::count(structure.nodes, "node", "nodes").c_str(), structure.maxDepth, 1000. * seconds, options.out.c_str());
    out.print("training accuracy: %.2f %% (%d of %d)\n", 100. * score.accuracy(), score.correct, score.total);
    out.print("exported policy agrees with OpenCV on %.2f %% (%zu of %zu)\n", 100. * agree / samples.size(), agree, samples.size());
    out.write({{"dataset", options.dataset}, {"samples", samples.size()}, {"classifier", classifierName(options.settings.kind)}, {"policy", policy.name}, {"file", options.out},
      {"structure", PolicyJson::structure(structure)}, {"training", PolicyJson::score(score)}, {"agreement", static_cast<double>(agree) / samples.size()},
      {"trainSeconds", seconds}});
    return CommandLine::done;
  }

  int run(Options options)
  {
    options.settings.kind = classifierKind(options.classifier);
    if(!options.compare && !isExportable(options.settings.kind))
    {
      std::cerr << "mcsda learn: --classifier: a " << options.classifier << " classifier cannot be exported to a policy; use tree or forest, or --compare\n";
      return CommandLine::badInput;
    }
    return CommandLine::runLoading("mcsda learn", [&] {
      options.settings.goalLineFeatures = options.features == FeatureSets::goalLine;
      options.settings.ownGoal = configuredOwnGoal(CommonOptions::configDirectory(options.config));
      const std::vector<DefenderSample> samples = DefenderDataset::read(options.dataset);
      if(samples.size() < (options.compare ? static_cast<std::size_t>(options.folds) : 1u))
      {
        std::cerr << "mcsda learn: " << options.dataset << " has " << Figures::count(static_cast<long long>(samples.size()), "sample", "samples") << ", too few to "
                  << (options.compare ? "cross-validate" : "learn from") << "\n";
        return CommandLine::badInput;
      }
      // One core: the training times are those the trainer's budget is stated in, and OpenCV's
      // thread pool only waits for the CPU on a busy machine.
      cv::setNumThreads(1);
      return options.compare ? compare(samples, options) : learn(samples, options);
    });
  }

  CommandLine::Run declare(CLI::App& app)
  {
    auto options = std::make_shared<Options>();
    CommandLine::describe(app, description);
    app.add_option("DATASET", options->dataset, "the dataset (mcsda collect, or a trainer's dataset.dat)")->required();
    app.add_option("--classifier", options->classifier, "the kind of classifier")->check(CLI::IsMember({"tree", "forest", "knn", "mlp"}))->capture_default_str()->type_name("KIND");
    app.add_flag("--compare", options->compare, "cross-validate all four kinds instead, write nothing");
    app.add_option("--folds", options->folds, "folds of the cross-validation")->check(CommonOptions::range(2, 100))->capture_default_str()->type_name("K");
    app.add_option("--out", options->out, "the policy file (point defenderPolicyProvider.cfg's policyFile at it)")->capture_default_str()->type_name("FILE");
    CommonOptions::addSeed(app, options->settings.seed);
    app.add_option("--trees", options->settings.trees, "forest size")->check(CommonOptions::range(1, 1000))->capture_default_str()->type_name("N");
    app.add_option("--depth", options->settings.maxDepth, "maximum depth")->check(CommonOptions::range(1, 30))->capture_default_str()->type_name("D");
    app.add_option("--min-samples", options->settings.minSampleCount, "smallest node to split")->check(CommonOptions::range(1))->capture_default_str()->type_name("M");
    app.add_option("--features", options->features, "paper (the paper's six) or goalLine (also the robot's place relative to the line from the own goal to the ball; Docs/MCSDA.md)")
      ->check(CLI::IsMember({std::string(FeatureSets::paper), std::string(FeatureSets::goalLine)}))
      ->capture_default_str()
      ->type_name("SET");
    CommonOptions::addConfig(app, options->config);
    CommonOptions::addJson(app, options->json);
    return [options](const std::vector<std::string>&) { return run(*options); };
  }
}

MCSDA_COMMAND(learn, "learn", "train a classifier on a dataset and write the policy, or compare classifiers", declare);
