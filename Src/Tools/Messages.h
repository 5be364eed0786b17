/**
 * @file Tools/Messages.h
 *
 * The wordings shared by every error message: a file that cannot be read, and offending tokens
 * cut to a readable length (a 10 MB key is echoed as its first 80 characters and its size).
 */

#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace Messages
{
  /** The most characters of a token that a message echoes. */
  constexpr std::size_t tokenLimit = 80;

  /** "PATH: cannot read the file (REASON)": how every reader says that a file is missing or unreadable (the reason found out anew). */
  std::string unreadable(const std::string& path);

  /** "NAME: not found on the configuration search path": a configuration file that no folder of File::getConfigSearchPath has. */
  std::string notOnSearchPath(const std::string& name);

  /** The token itself if it has at most tokenLimit bytes, else its first ones (whole UTF-8 characters) and "… (N bytes)". */
  std::string cut(const std::string& token);

  /** The text with every word (a run without spaces or quotes) longer than 400 bytes (longer than any path) cut as cut() does. */
  std::string cutWords(const std::string& text);
}

/** A file that cannot be read at all (missing, a folder, not permitted): what() is Messages::unreadable; bad input (exit code 2). */
class UnreadableFileError : public std::runtime_error
{
public:
  explicit UnreadableFileError(const std::string& path) : std::runtime_error(Messages::unreadable(path)) {}
};
