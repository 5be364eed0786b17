/**
 * @file Platform/OutputFile.cpp
 *
 * Implementation of the output targets (POSIX).
 */

#include "OutputFile.h"
#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
  constexpr int maxLinks = 40; // as Linux follows at most

  std::string folderOf(const std::string& path)
  {
    const std::string folder = std::filesystem::path(path).parent_path().string();
    return folder.empty() ? "." : folder;
  }

  void syncFolder(const std::string& path)
  {
    // Makes a rename durable; some file systems cannot sync a folder, which is no error.
    const int folder = ::open(folderOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if(folder >= 0)
    {
      ::fsync(folder);
      ::close(folder);
    }
  }

  /** One registered temporary: state 0 free, 1 being filled, 2 to be removed by a signal. */
  struct Slot
  {
    std::atomic<int> state{0};
    char path[PATH_MAX];
  };
  std::array<Slot, 64> slots;
}

OutputTarget::Target OutputTarget::resolve(const std::string& path)
{
  std::string current = path;
  for(int links = 0; links <= maxLinks; ++links)
  {
    struct stat info;
    if(::lstat(current.c_str(), &info) != 0)
    {
      if(errno == ENOENT)
        return {replaced, current};
      throw std::runtime_error(path + ": cannot write there (" + std::strerror(errno) + ")");
    }
    if(S_ISREG(info.st_mode))
      return {replaced, current};
    if(S_ISCHR(info.st_mode) || S_ISBLK(info.st_mode) || S_ISFIFO(info.st_mode))
      return {direct, current};
    if(S_ISDIR(info.st_mode))
      throw std::runtime_error(path + ": cannot write there: it is a directory");
    if(!S_ISLNK(info.st_mode))
      throw std::runtime_error(path + ": cannot write there: it is neither a file nor a device nor a FIFO");
    std::string link(static_cast<std::size_t>(PATH_MAX), '\0');
    const ssize_t length = ::readlink(current.c_str(), link.data(), link.size());
    if(length < 0)
      throw std::runtime_error(path + ": cannot read the link " + current + " (" + std::strerror(errno) + ")");
    link.resize(static_cast<std::size_t>(length));
    current = link.front() == '/' ? link : (std::filesystem::path(current).parent_path() / link).string();
  }
  throw std::runtime_error(path + ": cannot write there: more than " + std::to_string(maxLinks) + " symbolic links in a row");
}

OutputFile::OutputFile(const std::string& path, const std::string& temporarySuffix) : given(path), target(OutputTarget::resolve(path))
{
  if(target.kind == OutputTarget::direct)
  {
    written = target.path;
    fd = ::open(written.c_str(), O_WRONLY | O_CLOEXEC);
  }
  else
  {
    written = target.path + (temporarySuffix.empty() ? ".tmp" + std::to_string(::getpid()) : temporarySuffix);
    registration = OutputTemporaries::add(written);
    fd = ::open(written.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  }
  if(fd < 0)
  {
    const std::string reason = std::strerror(errno);
    OutputTemporaries::forget(registration);
    throw std::runtime_error(given + ": cannot write (" + reason + ")");
  }
}

OutputFile::~OutputFile()
{
  if(fd >= 0)
    ::close(fd);
  if(!committed && target.kind == OutputTarget::replaced)
    ::unlink(written.c_str());
  OutputTemporaries::forget(registration);
}

void OutputFile::write(const void* data, std::size_t size)
{
  if(fd < 0)
    throw std::logic_error(given + ": the output is closed");
  const char* bytes = static_cast<const char*>(data);
  for(std::size_t done = 0; done < size;)
  {
    const ssize_t n = ::write(fd, bytes + done, size - done);
    if(n <= 0)
    {
      if(n < 0 && errno == EINTR)
        continue;
      if(n == 0)
        errno = EIO;
      fail(given, "cannot write");
    }
    done += static_cast<std::size_t>(n);
  }
}

void OutputFile::commit()
{
  if(fd < 0)
    throw std::logic_error(given + ": the output is closed");
  if(target.kind == OutputTarget::replaced && ::fsync(fd) != 0)
    fail(given, "cannot sync");
  const int closing = fd;
  fd = -1;
  if(::close(closing) != 0)
    fail(given, "cannot close");
  if(target.kind == OutputTarget::replaced)
  {
    if(std::rename(written.c_str(), target.path.c_str()) != 0)
      fail(target.path, "cannot rename " + written + " to it");
    syncFolder(target.path);
  }
  committed = true;
}

void OutputFile::fail(const std::string& file, const std::string& what)
{
  throw std::runtime_error(file + ": " + what + " (" + std::strerror(errno) + ")");
}

int OutputTemporaries::add(const std::string& path)
{
  if(path.size() >= PATH_MAX)
    return -1;
  for(std::size_t i = 0; i < slots.size(); ++i)
  {
    int free = 0;
    if(slots[i].state.compare_exchange_strong(free, 1))
    {
      std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
      slots[i].state = 2;
      return static_cast<int>(i);
    }
  }
  return -1;
}

void OutputTemporaries::forget(int slot)
{
  if(slot >= 0 && slot < static_cast<int>(slots.size()))
    slots[static_cast<std::size_t>(slot)].state = 0;
}

void OutputTemporaries::remove()
{
  for(Slot& slot : slots)
    if(slot.state == 2)
      ::unlink(slot.path);
}
