// The tools' checks of their output paths, made before any work: no output
// may name the input or another output, and each must be writable; and
// their clean-up on SIGINT and SIGTERM, so that an interrupted run leaves
// no partial file.
#pragma once

#include <intact/base/exceptions.h>
#include <intact/io/write_atomically.h>

#include <csignal>
#include <cstdlib>
#include <string>
#include <sys/stat.h>
#include <utility>
#include <vector>

namespace intact::tools
{
  /// The file @p path names, as the directory's real path and the last name.
  inline std::string
  canonical_target(const std::string &path)
  {
    const std::size_t slash = path.rfind('/');
    const std::string directory = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    char *real = ::realpath(directory.c_str(), nullptr);
    if (real == nullptr)
      return path;
    std::string target = std::string(real) + "/" + name;
    std::free(real);
    return target;
  }

  /// Whether @p a and @p b are one file: the same inode, or the same target path.
  inline bool
  same_file(const std::string &a, const std::string &b)
  {
    struct stat sa, sb;
    if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
      return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    return canonical_target(a) == canonical_target(b);
  }

  /**
   * An error message, or "" if the outputs (option, path; empty paths are
   * not given) are all writable and none names @p input or another.
   */
  inline std::string
  check_output_paths(const std::string &input, const std::vector<std::pair<std::string, std::string>> &outputs)
  {
    for (std::size_t i = 0; i < outputs.size(); ++i)
      {
        const auto &[option, path] = outputs[i];
        if (path.empty())
          continue;
        if (!input.empty() && same_file(input, path))
          return option + " '" + path + "' names the input file: refusing to overwrite it";
        for (std::size_t j = 0; j < i; ++j)
          if (!outputs[j].second.empty() && same_file(outputs[j].second, path))
            return outputs[j].first + " and " + option + " name the same file '" + path + "'";
        try
          {
            require_writable(path);
          }
        catch (const Error &e)
          {
            return std::string(e.what()) + " (" + option + "); no output written";
          }
      }
    return "";
  }

  /// Removes the partial outputs, then dies of the signal as it would have.
  extern "C" inline void
  remove_partial_outputs_and_die(const int signal)
  {
    remove_partial_outputs();
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }

  /// Installs the clean-up for SIGINT and SIGTERM (SIGKILL cannot be caught).
  inline void
  clean_up_on_signals()
  {
    std::signal(SIGINT, remove_partial_outputs_and_die);
    std::signal(SIGTERM, remove_partial_outputs_and_die);
    std::signal(SIGHUP, remove_partial_outputs_and_die);
  }
} // namespace intact::tools
