/**
 * @file Learning/Report/ReportInput.h
 *
 * What mcsda report reads from a pipeline folder DIR: the stage outputs DIR/stages/NAME.json
 * (parsed with nlohmann-json), DIR/run.json and whether DIR/video/headToHead.mp4 exists. Every
 * problem is a ReportInputError that names the file ("DIR/stages/x.json: byte 12: ...").
 */

#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

/** A missing or malformed input file of the report: the message starts with the file's path. */
class ReportInputError : public std::runtime_error
{
public:
  ReportInputError(const std::string& file, const std::string& message) : std::runtime_error(file + ": " + message) {}
  /** A file that cannot be read, in the one wording (Messages::unreadable). */
  explicit ReportInputError(const std::string& unreadableFile);
};

struct ReportInput
{
  std::string directory;
  std::map<std::string, nlohmann::json> stages; /**< By name (collect, train, ...); an optional stage not run is absent. */
  std::map<std::string, std::string> files; /**< The path of each stage's file, by name (also of those absent). */
  nlohmann::json run; /**< DIR/run.json, null if the pipeline wrote none. */
  bool video = false; /**< Whether DIR/video/headToHead.mp4 exists. */

  bool has(const std::string& stage) const { return stages.count(stage) != 0; }
};

namespace ReportInputs
{
  /** The stages a report needs (collect, train, headToHead), then the optional ones. */
  extern const char* const requiredStages[3];
  extern const char* const optionalStages[10];

  /** The path of the video, relative to DIR (also the page's link). */
  extern const char* const videoPath;

  /** Reads DIR's inputs; throws ReportInputError for a missing required file or malformed JSON. */
  ReportInput read(const std::string& directory);

  /** A JSON file parsed; throws ReportInputError ("FILE: byte N: ...") if it is malformed, or cannot be read. */
  nlohmann::json parse(const std::string& file);

  /**
   * The iteration of a policy from its file name: mcsdaImitation.cfg 0, mcsdaIteration<i>.cfg i;
   * -1 for any other name.
   */
  int iterationOf(const std::string& policyFile);

  /** nlohmann's message without its "[json.exception.x.n] " prefix. */
  std::string plainMessage(const std::exception& error);
}
