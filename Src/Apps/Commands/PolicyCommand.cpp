/**
 * @file Apps/Commands/PolicyCommand.cpp
 *
 * mcsda policy info: what a policy file holds, and how it does on a dataset.
 */

#include "CommandLine.h"
#include "CommonOptions.h"
#include "Learning/Policy/OwnGoal.h"
#include "Results.h"
#include "Learning/Policy/PolicyFile.h"
#include "Learning/Policy/PolicyJson.h"
#include "Learning/Policy/PolicyStatistics.h"
#include "Tools/Streams/TypeRegistry.h"
#include <memory>

namespace
{
  const char* const description =
    "info reads a policy file (.cfg, as the plugin's DefenderPolicyProvider does) and prints its name,\n"
    "iteration, trees, nodes, leaves, maximum depth, how often each feature is tested, the actions of its\n"
    "leaves and its structure check. A malformed or invalid file gives FILE:LINE: messages.\n";

  const char* const featureNames[DefenderFeatures::goalLineCount] = {"robot x", "robot y", "ball x", "ball y", "ball vx", "ball vy", "goal-line offset", "goal-line fraction",
    "robot - ball x", "robot - ball y"};

  struct Options
  {
    std::string file, dataset, json, config;
  };

  void printInfo(Results& out, const std::string& file, const DefenderPolicy& policy, const PolicyStructure& structure, const std::string& problem)
  {
    out.print("%s\nname: %s\niteration: %d\ntrees: %d\nnodes: %d\nleaves: %d\nmax depth: %d\n", file.c_str(), policy.name.c_str(), policy.iteration, structure.trees, structure.nodes,
      structure.leaves, structure.maxDepth);
    out.print("feature uses:");
    for(int f = 0; f < (policy.usesGoalLine() ? DefenderFeatures::goalLineCount : DefenderFeatures::count); ++f)
      out.print("%s %s %d", f ? "," : "", featureNames[f], structure.featureUses[f]);
    out.print("\nleaf actions:");
    for(int a = 0; a < DefenderAction::numOfActions; ++a)
      out.print("%s %s %d", a ? "," : "", TypeRegistry::getEnumName(static_cast<DefenderAction::Action>(a)), structure.leafActions[a]);
    out.print("\ncheck: %s\n", problem.empty() ? "valid" : problem.c_str());
  }

  void printScore(Results& out, const std::string& dataset, const PolicyScore& score)
  {
    out.print("\non %s: accuracy %.2f %% (%d of %d), %.1f ns (CPU) per decision\n", dataset.c_str(), 100. * score.accuracy(), score.correct, score.total, score.decisionNanoseconds);
    out.print("label \\ decided    %9s %9s %9s %9s %9s\n", "stand", "moveUp", "moveDown", "moveLeft", "moveRight");
    for(int a = 0; a < DefenderAction::numOfActions; ++a)
    {
      out.print("%-18s", TypeRegistry::getEnumName(static_cast<DefenderAction::Action>(a)));
      for(int b = 0; b < DefenderAction::numOfActions; ++b)
        out.print(" %9d", score.confusion[a][b]);
      out.print("\n");
    }
  }

  int info(const Options& options)
  {
    return CommandLine::runLoading("mcsda policy info", [&] {
      const DefenderPolicy policy = PolicyFile::read(options.file);
      const PolicyStructure structure = policyStructure(policy);
      const std::string problem = policy.check();
      Results out(options.json);
      printInfo(out, options.file, policy, structure, problem);
      nlohmann::json json = {{"file", options.file}, {"name", policy.name}, {"iteration", policy.iteration}, {"structure", PolicyJson::structure(structure)},
        {"check", problem.empty() ? "valid" : problem}};
      if(!options.dataset.empty())
      {
        const PolicyScore score = scorePolicy(policy, DefenderDataset::read(options.dataset), configuredOwnGoal(CommonOptions::configDirectory(options.config)));
        printScore(out, options.dataset, score);
        json["dataset"] = options.dataset;
        json["score"] = PolicyJson::score(score);
      }
      out.write(json);
      return CommandLine::done;
    });
  }

  CommandLine::Run declare(CLI::App& app)
  {
    auto options = std::make_shared<Options>();
    CommandLine::describe(app, description);
    app.require_subcommand(1);
    CLI::App* infoCommand = app.add_subcommand("info", "print what a policy file holds");
    infoCommand->add_option("FILE", options->file, "the policy file")->required();
    infoCommand->add_option("--dataset", options->dataset, "also its accuracy and confusion matrix on a dataset (mcsda collect) and the mean time of one decision")->type_name("FILE");
    CommonOptions::addJson(*infoCommand, options->json);
    CommonOptions::addConfig(*infoCommand, options->config);
    return [options](const std::vector<std::string>&) { return info(*options); };
  }
}

MCSDA_COMMAND(policy, "policy", "print what a policy file holds (policy info FILE [--dataset FILE])", declare);
