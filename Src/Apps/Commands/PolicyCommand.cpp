/**
 * @file Apps/Commands/PolicyCommand.cpp
 *
 * mcsda policy info: what a policy file holds, and how it does on a dataset.
 */

#include "CommandLine.h"
#include "Learning/Policy/PolicyFile.h"
#include "Learning/Policy/PolicyStatistics.h"
#include "Tools/Streams/TypeRegistry.h"
#include <cstdio>
#include <iostream>

namespace
{
  const char* const usage =
    "Usage: mcsda policy info FILE [--dataset FILE]\n\n"
    "Reads a policy file (.cfg, as the plugin's DefenderPolicyProvider does) and prints its name,\n"
    "iteration, trees, nodes, leaves, maximum depth, how often each feature is tested, the actions of\n"
    "its leaves and its structure check. A malformed or invalid file gives FILE:LINE: messages.\n"
    "  --dataset FILE  also its accuracy and confusion matrix on a dataset (mcsda collect) and the\n"
    "                  mean time of one decision\n";

  const char* const featureNames[DefenderFeatures::count] = {"robot x", "robot y", "ball x", "ball y", "ball vx", "ball vy"};

  void printInfo(const std::string& file, const DefenderPolicy& policy)
  {
    const PolicyStructure structure = policyStructure(policy);
    std::printf("%s\nname: %s\niteration: %d\ntrees: %d\nnodes: %d\nleaves: %d\nmax depth: %d\n", file.c_str(), policy.name.c_str(), policy.iteration, structure.trees, structure.nodes,
      structure.leaves, structure.maxDepth);
    std::printf("feature uses:");
    for(int f = 0; f < DefenderFeatures::count; ++f)
      std::printf("%s %s %d", f ? "," : "", featureNames[f], structure.featureUses[f]);
    std::printf("\nleaf actions:");
    for(int a = 0; a < DefenderAction::numOfActions; ++a)
      std::printf("%s %s %d", a ? "," : "", TypeRegistry::getEnumName(static_cast<DefenderAction::Action>(a)), structure.leafActions[a]);
    const std::string problem = policy.check();
    std::printf("\ncheck: %s\n", problem.empty() ? "valid" : problem.c_str());
  }

  void printScore(const std::string& dataset, const PolicyScore& score)
  {
    std::printf("\non %s: accuracy %.2f %% (%d of %d), %.1f ns (CPU) per decision\n", dataset.c_str(), 100. * score.accuracy(), score.correct, score.total, score.decisionNanoseconds);
    std::printf("label \\ decided    %9s %9s %9s %9s %9s\n", "stand", "moveUp", "moveDown", "moveLeft", "moveRight");
    for(int a = 0; a < DefenderAction::numOfActions; ++a)
    {
      std::printf("%-18s", TypeRegistry::getEnumName(static_cast<DefenderAction::Action>(a)));
      for(int b = 0; b < DefenderAction::numOfActions; ++b)
        std::printf(" %9d", score.confusion[a][b]);
      std::printf("\n");
    }
  }

  int run(const std::vector<std::string>& arguments)
  {
    if(CommandLine::wantsHelp(arguments))
    {
      std::cout << usage;
      return 0;
    }
    if(arguments.empty() || arguments[0] != "info")
    {
      std::cerr << "mcsda policy: unknown or missing sub-command" << (arguments.empty() ? "" : " '" + arguments[0] + "'") << " (see mcsda policy --help)\n";
      return CommandLine::badInput;
    }
    std::string file, dataset;
    for(std::size_t i = 1; i < arguments.size(); ++i)
    {
      const std::string& option = arguments[i];
      if(option == "--dataset" && i + 1 < arguments.size() && !arguments[i + 1].empty())
        dataset = arguments[++i];
      else if(option.rfind("--", 0) != 0 && file.empty())
        file = option;
      else
      {
        std::cerr << "mcsda policy info: bad option '" << option << "' (see mcsda policy --help)\n";
        return CommandLine::badInput;
      }
    }
    if(file.empty())
    {
      std::cerr << "mcsda policy info: no policy file given (see mcsda policy --help)\n";
      return CommandLine::badInput;
    }
    return CommandLine::runLoading("mcsda policy info", [&]() -> int {
      const DefenderPolicy policy = PolicyFile::read(file);
      printInfo(file, policy);
      if(!dataset.empty())
      {
        std::vector<DefenderSample> samples;
        try
        {
          samples = DefenderDataset::read(dataset);
        }
        catch(const DatasetError& error)
        {
          std::cerr << "mcsda policy info: " << error.what() << "\n";
          return CommandLine::badInput;
        }
        printScore(dataset, scorePolicy(policy, samples));
      }
      return 0;
    });
  }
}

MCSDA_COMMAND(policy, "policy", "print what a policy file holds (policy info FILE [--dataset FILE])", usage, run);
