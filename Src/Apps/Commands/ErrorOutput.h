/**
 * @file Apps/Commands/ErrorOutput.h
 *
 * The error output of a command: while an ErrorOutput exists, every line written to std::cerr is
 * prefixed with "mcsda COMMAND: " (unless it names a command already) and has its over-long words
 * cut (Messages::cutWords), so that each error line says who speaks and none is megabytes long.
 */

#pragma once

#include <memory>
#include <streambuf>
#include <string>

class ErrorOutput
{
public:
  /** @param command "mcsda match", "mcsda log info". */
  explicit ErrorOutput(const std::string& command);

  /** Writes a last unfinished line and restores std::cerr. */
  ~ErrorOutput();

  ErrorOutput(const ErrorOutput&) = delete;
  ErrorOutput& operator=(const ErrorOutput&) = delete;

  /** The line as written: prefixed with "COMMAND: " unless it starts with "mcsda", its long words cut; without its newline. */
  static std::string line(const std::string& command, const std::string& text);

private:
  class Lines;
  std::unique_ptr<Lines> lines;
  std::streambuf* previous;
};
