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
   * @p path, then renames it to @p path.  The temporary file has an
   * unpredictable name and is created exclusively (mkstemp: O_CREAT |
   * O_EXCL, never through a link planted in its place), so nobody can
   * make the write land elsewhere; a link at @p path itself is replaced,
   * not followed.  The finished file gets the usual permissions (0666 less
   * the umask).
   *
   * Throws intact::Error naming the path if the file cannot be created or
   * written; the temporary file is removed on every failure, including an
   * exception from @p write.  Until the rename the temporary file is
   * listed for remove_partial_outputs().
   */
  void
  write_atomically(const std::string &path, const std::function<void(std::ostream &)> &write);

  /**
   * Removes the temporary files of the writes under way.  Async-signal-
   * safe: a tool calls it from its SIGINT and SIGTERM handler, so that an
   * interrupted run leaves no partial file behind.
   */
  void
  remove_partial_outputs() noexcept;

  /**
   * Throws intact::Error, before any work is done, unless a file can be
   * created in the directory of @p path and @p path is not a directory:
   * a tool checks its outputs first so that a run that could not write
   * them fails at once, with nothing written.
   */
  void
  require_writable(const std::string &path);
} // namespace intact
