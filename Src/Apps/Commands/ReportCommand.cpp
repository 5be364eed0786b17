/**
 * @file Apps/Commands/ReportCommand.cpp
 *
 * mcsda report DIR: the report of a pipeline run (Docs/Report.md) from the stage outputs in DIR:
 * data/NAME.csv, figures/NAME.gp with their PNG and SVG (gnuplot), results.json and index.html.
 */

#include "CommandLine.h"
#include "CommonOptions.h"
#include "Results.h"
#include "Learning/Report/ReportCsv.h"
#include "Learning/Report/ReportData.h"
#include "Learning/Report/ReportFigures.h"
#include "Learning/Report/ReportPage.h"
#include "Learning/Report/ReportResults.h"
#include "Platform/File.h"
#include <filesystem>
#include <iostream>
#include <memory>

namespace
{
  const char* const description =
    "Writes the report of a pipeline run (Make/experiment) into DIR from the stage outputs the pipeline left\n"
    "there: DIR/stages/{collect,train,headToHead}.json (required), trainNone, initialisation, expert,\n"
    "otherOpponent, curveInitialised, curveNone (.json, optional), DIR/run.json and DIR/video/headToHead.mp4\n"
    "(optional). It writes DIR/data/*.csv (one per figure or table), DIR/figures/*.gp and their .png and .svg\n"
    "(drawn by gnuplot from the CSVs: cd DIR/figures; gnuplot NAME.gp re-plots), DIR/results.json (every\n"
    "number of the page) and DIR/index.html (self-contained; what was not run says so). It plays no match.\n"
    "A missing required stage file or malformed JSON names the file (and the byte) and gives exit code 2;\n"
    "gnuplot missing or failing gives 1.\n";

  struct Options
  {
    std::string directory, config, gnuplot = "gnuplot";
  };

  int report(const Options& options)
  {
    const std::string configDirectory = CommonOptions::configDirectory(options.config);
    const ReportInput input = ReportInputs::read(options.directory);
    const nlohmann::json tables = ReportData::tables(input);
    const std::filesystem::path directory(options.directory);
    std::filesystem::create_directories(directory / "data");
    for(const auto& [name, table] : tables.items())
      File::writeAtomically((directory / "data" / (name + ".csv")).string(), ReportCsv::write(table));
    for(const char* name : ReportData::tableNames)
      if(!tables.contains(name))
        std::filesystem::remove(directory / "data" / (std::string(name) + ".csv"));
    const std::vector<std::string> figures = ReportFigures::draw(options.directory, configDirectory, tables, options.gnuplot);
    const nlohmann::json results = ReportResults::build(input, tables, figures);
    File::writeAtomically((directory / "results.json").string(), results.dump(2) + "\n");
    File::writeAtomically((directory / "index.html").string(), ReportPage::write(results));
    std::vector<std::string> notRun;
    for(const auto& [stage, ran] : results.at("stages").items())
      if(!ran.get<bool>())
        notRun.push_back(stage);
    if(!input.video)
      notRun.push_back("video");
    std::cout << (directory / "index.html").string() << ": " << Figures::count(static_cast<long long>(tables.size()), "table", "tables") << ", "
              << Figures::count(static_cast<long long>(figures.size()), "figure", "figures") << "; not run: " << (notRun.empty() ? "nothing" : Figures::list(notRun)) << "\n";
    return CommandLine::done;
  }

  int run(const Options& options)
  {
    try
    {
      return report(options);
    }
    catch(const ReportInputError& error)
    {
      std::cerr << error.what() << "\n";
      return CommandLine::badInput;
    }
    catch(const std::exception& error)
    {
      std::cerr << error.what() << "\n";
      return CommandLine::failed;
    }
  }

  CommandLine::Run declare(CLI::App& app)
  {
    auto options = std::make_shared<Options>();
    CommandLine::describe(app, description);
    app.add_option("DIR", options->directory, "the pipeline's folder (its stages/ and run.json); the report goes into it")->required();
    CommonOptions::addConfig(app, options->config);
    app.add_option("--gnuplot", options->gnuplot, "the gnuplot program (a name on PATH or a path; Debian's gnuplot-nox)")->type_name("PROGRAM");
    return [options](const std::vector<std::string>&) { return run(*options); };
  }
}

MCSDA_COMMAND(report, "report", "write the report of a pipeline run (CSVs, gnuplot figures, results.json, index.html) into its folder", declare);
