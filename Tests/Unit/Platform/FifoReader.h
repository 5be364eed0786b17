/**
 * @file FifoReader.h
 *
 * A FIFO in a test folder with a reader on a thread of its own, to test outputs written into it.
 * A writer that replaces the FIFO instead of opening it would leave the reader waiting for ever;
 * finish() then opens the FIFO through a second name it keeps, so that the reader ends (with
 * nothing read) and the test fails instead of hanging.
 */

#pragma once

#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

class FifoReader
{
public:
  explicit FifoReader(const std::string& path) : path(path), spare(path + ".spare")
  {
    if(mkfifo(path.c_str(), 0600) != 0 || link(path.c_str(), spare.c_str()) != 0)
      throw std::runtime_error(path + ": cannot make the FIFO");
    reader = std::thread([this] {
      std::ifstream in(spare, std::ios::binary); // the FIFO even if a writer replaced its name
      std::ostringstream bytes;
      bytes << in.rdbuf();
      received = bytes.str();
    });
  }

  ~FifoReader()
  {
    if(reader.joinable())
      finish();
  }

  /** What the reader got; the spare name is removed. */
  std::string finish()
  {
    struct stat info;
    if(stat(path.c_str(), &info) != 0 || !S_ISFIFO(info.st_mode))
    {
      const int unblock = ::open(spare.c_str(), O_WRONLY);
      if(unblock >= 0)
        ::close(unblock);
    }
    reader.join();
    std::filesystem::remove(spare);
    return received;
  }

private:
  std::string path, spare, received;
  std::thread reader;
};
