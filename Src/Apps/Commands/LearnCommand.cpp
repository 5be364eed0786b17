/**
 * @file Apps/Commands/LearnCommand.cpp
 *
 * mcsda learn: trains a classifier on a dataset and writes the exported policy, or compares the
 * classifier kinds by cross-validation.
 */

#include "CommandLine.h"
#include "Learning/Classifiers/Classifier.h"
#include "Learning/Classifiers/CrossValidation.h"
#include "Learning/Policy/PolicyFile.h"
#include "Learning/Policy/PolicyStatistics.h"
#include <opencv2/core.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>

namespace
{
  const char* const usage =
    "Usage: mcsda learn DATASET [--classifier tree|forest|knn|mlp] [--compare] [--folds K]\n"
    "                   [--out FILE] [--seed S] [--trees N] [--depth D] [--min-samples M]\n\n"
    "Trains a classifier (OpenCV ml) on a dataset (mcsda collect) and writes it as a policy file\n"
    "that the plugin's DefenderPolicyProvider reads (tree and forest only); prints its accuracy on the\n"
    "dataset and how often the exported policy decides as OpenCV does. With --compare, prints the\n"
    "stratified K-fold cross-validation accuracy of all four kinds instead and writes nothing.\n"
    "  --classifier  default tree (see Docs/MCSDA.md, Classifiers)\n"
    "  --folds K     default 10          --seed S     default 1\n"
    "  --out FILE    default mcsdaImitation.cfg (point defenderPolicyProvider.cfg's policyFile at it)\n"
    "  --trees N, --depth D, --min-samples M   forest size, maximum depth, smallest node to split\n";

  int badOption(const std::string& option, const std::string& value)
  {
    std::cerr << "mcsda learn: bad option '" << option << (value.empty() ? "" : " " + value) << "' (see mcsda learn --help)\n";
    return CommandLine::badInput;
  }

  int compare(const std::vector<DefenderSample>& samples, int folds, const PolicyLearnerSettings& settings)
  {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<ClassifierScore> scores = compareClassifiers(samples, folds, settings.seed, settings);
    std::printf("%d-fold stratified cross-validation on %zu samples (seed %llu)\n", folds, samples.size(), static_cast<unsigned long long>(settings.seed));
    std::printf("%-8s %10s %9s %14s\n", "kind", "accuracy", "std", "train (ms)");
    for(const ClassifierScore& score : scores)
      std::printf("%-8s %9.2f %% %7.2f %% %14.1f\n", classifierName(score.kind).c_str(), 100. * score.meanAccuracy, 100. * score.stdAccuracy, 1000. * score.trainSeconds);
    std::printf("%.1f s wall\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return 0;
  }

  int learn(const std::vector<DefenderSample>& samples, const std::string& dataset, const std::string& out, const PolicyLearnerSettings& settings)
  {
    const auto start = std::chrono::steady_clock::now();
    const Classifier classifier(samples, settings);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    DefenderPolicy policy = classifier.exportPolicy();
    nameLearnedPolicy(policy, samples, settings);
    policy.name += " of " + dataset;

    const std::vector<DefenderAction::Action> predicted = classifier.predict(samples);
    std::size_t agree = 0;
    for(std::size_t i = 0; i < samples.size(); ++i)
      agree += policy.decide(samples[i].features) == predicted[i];
    const PolicyScore score = scorePolicy(policy, samples);
    const PolicyStructure structure = policyStructure(policy);
    PolicyFile::write(out, policy);
    std::printf("%s: %d trees, %d nodes, max depth %d, trained in %.1f ms, written to %s\n", policy.name.c_str(), structure.trees, structure.nodes, structure.maxDepth, 1000. * seconds,
      out.c_str());
    std::printf("training accuracy: %.2f %% (%d of %d)\n", 100. * score.accuracy(), score.correct, score.total);
    std::printf("exported policy agrees with OpenCV on %.2f %% (%zu of %zu)\n", 100. * agree / samples.size(), agree, samples.size());
    return 0;
  }

  int run(const std::vector<std::string>& arguments)
  {
    if(CommandLine::wantsHelp(arguments))
    {
      std::cout << usage;
      return 0;
    }
    PolicyLearnerSettings settings;
    std::string dataset, out = "mcsdaImitation.cfg";
    bool comparing = false;
    long long folds = 10;
    for(std::size_t i = 0; i < arguments.size(); ++i)
    {
      const std::string& option = arguments[i];
      if(option == "--compare")
      {
        comparing = true;
        continue;
      }
      if(option.rfind("--", 0) != 0)
      {
        if(!dataset.empty())
          return badOption(option, "");
        dataset = option;
        continue;
      }
      const std::string value = i + 1 < arguments.size() ? arguments[++i] : std::string();
      long long n = 0;
      if(option == "--classifier" && (value == "tree" || value == "forest" || value == "knn" || value == "mlp"))
        settings.kind = classifierKind(value);
      else if(option == "--folds" && CommandLine::parseInteger(value, n) && n >= 2 && n <= 100)
        folds = n;
      else if(option == "--seed" && CommandLine::parseInteger(value, n) && n >= 0)
        settings.seed = static_cast<std::uint64_t>(n);
      else if(option == "--trees" && CommandLine::parseInteger(value, n) && n >= 1 && n <= 1000)
        settings.trees = static_cast<int>(n);
      else if(option == "--depth" && CommandLine::parseInteger(value, n) && n >= 1 && n <= 30)
        settings.maxDepth = static_cast<int>(n);
      else if(option == "--min-samples" && CommandLine::parseInteger(value, n) && n >= 1)
        settings.minSampleCount = static_cast<int>(n);
      else if(option == "--out" && !value.empty())
        out = value;
      else
        return badOption(option, value);
    }
    if(dataset.empty())
    {
      std::cerr << "mcsda learn: no dataset given (see mcsda learn --help)\n";
      return CommandLine::badInput;
    }
    if(!comparing && !isExportable(settings.kind))
    {
      std::cerr << "mcsda learn: a " << classifierName(settings.kind) << " classifier cannot be exported to a policy; use tree or forest, or --compare\n";
      return CommandLine::badInput;
    }
    std::vector<DefenderSample> samples;
    try
    {
      samples = DefenderDataset::read(dataset);
    }
    catch(const DatasetError& error)
    {
      std::cerr << "mcsda learn: " << error.what() << "\n";
      return CommandLine::badInput;
    }
    if(samples.size() < (comparing ? static_cast<std::size_t>(folds) : 1u))
    {
      std::cerr << "mcsda learn: " << dataset << " has " << samples.size() << " samples, too few to " << (comparing ? "cross-validate" : "learn from") << "\n";
      return CommandLine::badInput;
    }
    // One core: the training times are those the trainer's budget is stated in, and OpenCV's
    // thread pool only waits for the CPU on a busy machine.
    cv::setNumThreads(1);
    return CommandLine::runLoading("mcsda learn", [&] { return comparing ? compare(samples, static_cast<int>(folds), settings) : learn(samples, dataset, out, settings); });
  }
}

MCSDA_COMMAND(learn, "learn", "train a classifier on a dataset and write the policy, or compare classifiers", usage, run);
