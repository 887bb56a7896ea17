/**
 * @file
 * The errors of a reader: which file, which line, which element.
 */
#pragma once

#include <intact/base/exceptions.h>

#include <string>

namespace intact
{
  /// An input file that cannot be read as what it claims to be.
  class InputError : public Error
  {
  public:
    InputError(const std::string &file, std::size_t line, const std::string &problem);
    std::string file;
    /// 1-based line of the problem, 0 when the whole file is at fault.
    std::size_t line;
    std::string problem;
  };

  /**
   * An input that cannot be opened at all: missing, unreadable, a
   * directory or a device.  The file's contents were never judged, so the
   * tools report it as an I/O error (exit code 1), not as invalid input.
   */
  class FileAccessError : public InputError
  {
  public:
    FileAccessError(const std::string &file, const std::string &problem);
  };

  /**
   * Throws FileAccessError unless @p path names a regular file (through
   * links) that can be opened for reading.  Readers call it first, so that
   * a directory, a FIFO or /dev/zero is refused before a byte is read.
   */
  void
  require_regular_file(const std::string &path);
} // namespace intact
