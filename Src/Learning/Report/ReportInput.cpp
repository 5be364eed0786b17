/**
 * @file Learning/Report/ReportInput.cpp
 */

#include "ReportInput.h"
#include "Platform/File.h"
#include "Tools/Messages.h"
#include <filesystem>

ReportInputError::ReportInputError(const std::string& unreadableFile) : std::runtime_error(Messages::unreadable(unreadableFile)) {}

const char* const ReportInputs::requiredStages[3] = {"collect", "train", "headToHead"};
const char* const ReportInputs::optionalStages[10] = {"trainNone", "initialisation", "expert", "otherOpponent", "curveInitialised", "curveNone", "trainGoalSide", "headToHeadGoalSide",
  "expertGoalSide", "otherOpponentGoalSide"};
const char* const ReportInputs::videoPath = "video/headToHead.mp4";

std::string ReportInputs::plainMessage(const std::exception& error)
{
  const std::string message = error.what();
  const std::size_t end = message.rfind("[json.exception.", 0) == 0 ? message.find("] ") : std::string::npos;
  return end == std::string::npos ? message : message.substr(end + 2);
}

nlohmann::json ReportInputs::parse(const std::string& file)
{
  std::string text;
  if(!File::readText(file, text))
    throw ReportInputError(file);
  try
  {
    return nlohmann::json::parse(text);
  }
  catch(const nlohmann::json::parse_error& error)
  {
    throw ReportInputError(file, "byte " + std::to_string(error.byte) + ": malformed JSON: " + plainMessage(error));
  }
}

ReportInput ReportInputs::read(const std::string& directory)
{
  ReportInput input;
  input.directory = directory;
  const auto stageFile = [&](const std::string& name) { return (std::filesystem::path(directory) / "stages" / (name + ".json")).string(); };
  for(const char* name : requiredStages)
  {
    input.files[name] = stageFile(name);
    input.stages[name] = parse(input.files[name]);
  }
  for(const char* name : optionalStages)
  {
    input.files[name] = stageFile(name);
    if(std::filesystem::exists(input.files[name]))
      input.stages[name] = parse(input.files[name]);
  }
  const std::string runFile = (std::filesystem::path(directory) / "run.json").string();
  if(std::filesystem::exists(runFile))
    input.run = parse(runFile);
  input.video = std::filesystem::is_regular_file(std::filesystem::path(directory) / videoPath);
  return input;
}

int ReportInputs::iterationOf(const std::string& policyFile)
{
  const std::string name = std::filesystem::path(policyFile).filename().string();
  if(name == "mcsdaImitation.cfg")
    return 0;
  const std::string prefix = "mcsdaIteration", suffix = ".cfg";
  if(name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return -1;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if(digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  return std::stoi(digits);
}
