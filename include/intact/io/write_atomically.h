/**
 * @file
 * Output files appear whole or not at all: the text goes to a temporary
 * file beside the target, which is renamed over it only once everything is
 * written and flushed.
 */
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace intact
{
  /**
   * Calls @p write on a stream to a temporary file in the directory of
   * @p path, then renames it to @p path.  Throws intact::Error naming the
   * path if the file cannot be created or written; the temporary file is
   * removed on every failure, including an exception from @p write.
   */
  void
  write_atomically(const std::string &path, const std::function<void(std::ostream &)> &write);
} // namespace intact
