/**
 * @file Learning/Report/ReportFigures.cpp
 */

#include "ReportFigures.h"
#include "ReportData.h"
#include "ReportInput.h"
#include "Platform/File.h"
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace
{
  /** Runs gnuplot on the script in the folder; throws ReportFigures::Error with its own messages if it fails. */
  void runGnuplot(const std::string& gnuplot, const std::string& folder, const std::string& script)
  {
    const std::string log = folder + "/gnuplot.log";
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addchdir_np(&actions, folder.c_str());
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "gnuplot.log", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    std::vector<std::string> arguments = {gnuplot, script};
    std::vector<char*> argv;
    for(std::string& argument : arguments)
      argv.push_back(argument.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int started = posix_spawnp(&pid, gnuplot.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if(started != 0)
      throw ReportFigures::Error("cannot run " + gnuplot + " (Debian's gnuplot-nox draws the figures): " + std::strerror(started));
    int status = 0;
    while(waitpid(pid, &status, 0) < 0 && errno == EINTR)
      continue;
    std::string output;
    File::readText(log, output);
    if(!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    {
      if(WIFEXITED(status) && WEXITSTATUS(status) == 127)
        throw ReportFigures::Error("cannot run " + gnuplot + " (Debian's gnuplot-nox draws the figures): not found");
      throw ReportFigures::Error(gnuplot + " failed on figures/" + script + (WIFEXITED(status) ? " (exit " + std::to_string(WEXITSTATUS(status)) + ")" : " (killed)") +
        (output.empty() ? "" : ":\n" + output));
    }
  }

  /** The template with its placeholders replaced. */
  void replaceAll(std::string& text, const std::string& what, const std::string& by)
  {
    for(std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + by.size()))
      text.replace(at, what.size(), by);
  }

  std::string script(const std::string& templateText, const ReportFigure& figure)
  {
    std::string text = templateText;
    if(figure.source)
      replaceAll(text, figure.source, figure.name);
    replaceAll(text, "@TITLE_PREFIX@", figure.titlePrefix);
    for(const auto& [placeholder, number] : {std::make_pair(std::string("@MOVING_AVERAGE_SECONDS@"), ReportData::movingAverageSeconds),
          std::make_pair(std::string("@MOVING_AVERAGE_ITERATIONS@"), ReportData::movingAverageIterations)})
    {
      const std::string value = std::to_string(number);
      for(std::size_t at = text.find(placeholder); at != std::string::npos; at = text.find(placeholder, at + value.size()))
        text.replace(at, placeholder.size(), value);
    }
    return text;
  }

  /** A fresh folder DIR/.figuresXXXXXX (beside data/, so the scripts' ../data/ paths hold), removed at the end. */
  struct WorkFolder
  {
    std::string path;
    explicit WorkFolder(const std::string& directory)
    {
      std::string pattern = (std::filesystem::path(directory) / ".figuresXXXXXX").string();
      if(!mkdtemp(pattern.data()))
        throw ReportFigures::Error("cannot create a folder in " + directory + ": " + std::strerror(errno));
      path = pattern;
    }
    ~WorkFolder()
    {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
}

const std::vector<ReportFigure>& ReportFigures::all()
{
  static const std::vector<ReportFigure> figures = {
    {"fig3Reward", "Fig. 3: the defenders' normalised average reward per iteration", {"fig3Reward"}},
    {"fig4Interceptions", "Fig. 4: the defenders' interceptions per iteration", {"fig4Interceptions"}},
    {"table1Scores", "Table 1: the paired goal difference per iteration", {"table1Scores"}},
    {"fig5Initialisation", "Fig. 5: initialised against non-initialised learner", {"fig5Initialisation", "fig5Summary"}},
    {"learningCurves", "Learning curves: mean V(s, a*) of the labelled states per iteration", {"learningCurves"}},
    {"learningCurveEvaluations", "Learning curves: the quick evaluations' reward", {"learningCurveEvaluations"}},
    {"defenderHeatMaps", "Where the defender stands against the expert team: imitation and the last iteration", {"defenderHeatMaps"}},
    {"fig3RewardGoalSide", "The goalSide preset, Fig. 3: the defenders' normalised average reward per iteration", {"fig3RewardGoalSide"}, "fig3Reward", "goalSide preset: "},
    {"fig4InterceptionsGoalSide", "The goalSide preset, Fig. 4: the defenders' interceptions per iteration", {"fig4InterceptionsGoalSide"}, "fig4Interceptions", "goalSide preset: "},
    {"table1ScoresGoalSide", "The goalSide preset, Table 1: the paired goal difference per iteration", {"table1ScoresGoalSide"}, "table1Scores", "goalSide preset: "},
    {"defenderHeatMapsGoalSide", "The goalSide preset: where the defender stands against the expert team", {"defenderHeatMapsGoalSide"}, "defenderHeatMaps", "goalSide preset: "}};
  return figures;
}

std::vector<std::string> ReportFigures::draw(const std::string& directory, const std::string& configDirectory, const nlohmann::json& tables, const std::string& gnuplot)
{
  const std::filesystem::path figures = std::filesystem::path(directory) / "figures";
  std::filesystem::create_directories(figures);
  std::vector<std::string> drawn;
  for(const ReportFigure& figure : all())
  {
    bool complete = true;
    for(const char* table : figure.tables)
      complete = complete && tables.contains(table) && !tables.at(table).at("rows").empty();
    if(!complete)
    {
      for(const char* extension : {".png", ".svg", ".gp"})
        std::filesystem::remove(figures / (std::string(figure.name) + extension));
      continue;
    }
    const std::string templateFile = configDirectory + "/Report/" + (figure.source ? figure.source : figure.name) + ".gp";
    std::string templateText;
    if(!File::readText(templateFile, templateText))
      throw ReportInputError(templateFile);
    const std::string name = std::string(figure.name) + ".gp";
    const std::string text = script(templateText, figure);
    const WorkFolder work(directory);
    File::writeAtomically(work.path + "/" + name, text);
    runGnuplot(gnuplot, work.path, name);
    for(const char* extension : {".png", ".svg"})
    {
      const std::string image = std::string(figure.name) + extension;
      if(!std::filesystem::is_regular_file(work.path + "/" + image))
        throw Error("figures/" + name + " wrote no " + image);
      std::filesystem::rename(work.path + "/" + image, figures / image);
    }
    File::writeAtomically((figures / name).string(), text);
    drawn.push_back(figure.name);
  }
  return drawn;
}
