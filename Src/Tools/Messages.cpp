/**
 * @file Tools/Messages.cpp
 */

#include "Messages.h"
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
  constexpr std::size_t wordLimit = 400; /**< The longest word that cutWords leaves whole */
}

std::string Messages::unreadable(const std::string& path)
{
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  int error = fd < 0 ? errno : 0;
  struct stat info;
  if(fd >= 0)
  {
    if(::fstat(fd, &info) == 0 && S_ISDIR(info.st_mode))
      error = EISDIR;
    ::close(fd);
  }
  return path + ": cannot read the file" + (error ? std::string(" (") + std::strerror(error) + ")" : std::string());
}

std::string Messages::notOnSearchPath(const std::string& name)
{
  return name + ": not found on the configuration search path";
}

std::string Messages::cut(const std::string& token)
{
  if(token.size() <= tokenLimit)
    return token;
  std::size_t end = tokenLimit;
  while(end > 0 && (static_cast<unsigned char>(token[end]) & 0xC0) == 0x80) // not inside a UTF-8 character
    --end;
  return token.substr(0, end) + "… (" + std::to_string(token.size()) + " bytes)";
}

std::string Messages::cutWords(const std::string& text)
{
  static const char* const separators = " \t\n'\"";
  std::string result;
  for(std::size_t start = 0; start < text.size();)
  {
    const std::size_t wordStart = text.find_first_not_of(separators, start);
    result.append(text, start, (wordStart == std::string::npos ? text.size() : wordStart) - start);
    if(wordStart == std::string::npos)
      break;
    std::size_t wordEnd = text.find_first_of(separators, wordStart);
    if(wordEnd == std::string::npos)
      wordEnd = text.size();
    result += wordEnd - wordStart > wordLimit ? cut(text.substr(wordStart, wordEnd - wordStart)) : text.substr(wordStart, wordEnd - wordStart);
    start = wordEnd;
  }
  return result;
}
