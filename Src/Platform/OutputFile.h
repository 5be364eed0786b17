/**
 * @file Platform/OutputFile.h
 *
 * The one place that decides how an output reaches the path it is given:
 * - a regular file, or a path that does not exist yet, is replaced atomically: written to a
 *   temporary file in the same folder, fsynced, renamed over it (the folder fsynced too);
 * - a symbolic link is followed to the end of its chain (a relative target against the link's
 *   folder) and that final target replaced atomically, so the link stays;
 * - a character or block device or a FIFO is opened and written directly (no temporary, no rename);
 * - a directory, a socket or a loop of links is refused.
 * The temporaries are registered with OutputTemporaries, so that a signal that ends the process
 * removes them.
 */

#pragma once

#include <cstddef>
#include <string>

namespace OutputTarget
{
  enum Kind
  {
    replaced, /**< Written to a temporary beside it and renamed over it. */
    direct, /**< A device or a FIFO: written as it is. */
  };

  struct Target
  {
    Kind kind;
    std::string path; /**< What is written: the final target of a link, else the path given. */
  };

  /** How the path is written; throws std::runtime_error "PATH: cannot write there: it is a directory" and the like. */
  Target resolve(const std::string& path);
}

/** An output being written: opened by the constructor, in place by commit(), dropped by a destructor before that. */
class OutputFile
{
public:
  /**
   * Opens the target (OutputTarget::resolve). A replaced target is written to its final path
   * plus the suffix (default ".tmp" and the process id). Throws std::runtime_error naming the path.
   */
  explicit OutputFile(const std::string& path, const std::string& temporarySuffix = "");

  /** Removes the temporary unless commit() succeeded. */
  ~OutputFile();

  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /** Writes all bytes; throws std::runtime_error "PATH: cannot write (reason)". */
  void write(const void* data, std::size_t size);
  void write(const std::string& bytes) { write(bytes.data(), bytes.size()); }

  /** Flushes, fsyncs and renames the temporary over the target (a direct target is only closed); throws std::runtime_error. */
  void commit();

  /** The path given. */
  const std::string& path() const { return given; }

  /** The file being written: the temporary of a replaced target, the target itself of a direct one. */
  const std::string& writtenPath() const { return written; }

  OutputTarget::Kind kind() const { return target.kind; }

private:
  [[noreturn]] void fail(const std::string& file, const std::string& what);

  std::string given;
  OutputTarget::Target target;
  std::string written;
  int fd = -1;
  int registration = -1;
  bool committed = false;
};

/**
 * The temporary files of outputs being written, removed by a signal handler before it ends the
 * process (remove() is async-signal-safe). At most 64 at once; more are written but not registered.
 */
namespace OutputTemporaries
{
  /** Registers a path; returns its slot, or -1 if all are taken. */
  int add(const std::string& path);

  /** Forgets a slot from add (-1 is ignored). */
  void forget(int slot);

  /** Unlinks every registered path; async-signal-safe. */
  void remove();
}
