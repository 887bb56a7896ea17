#include <intact/io/input_error.h>

#include <cerrno>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

namespace intact
{
  namespace
  {
    std::string
    located(const std::string &file, const std::size_t line, const std::string &problem)
    {
      std::string s = file;
      if (line != 0)
        s.append(":").append(std::to_string(line));
      return s.append(": ").append(problem);
    }
  } // namespace

  InputError::InputError(const std::string &file_, const std::size_t line_, const std::string &problem_)
    : Error(located(file_, line_, problem_))
    , file(file_)
    , line(line_)
    , problem(problem_)
  {}

  FileAccessError::FileAccessError(const std::string &file_, const std::string &problem_)
    : InputError(file_, 0, problem_)
  {}

  void
  require_regular_file(const std::string &path)
  {
    struct stat info;
    if (::stat(path.c_str(), &info) != 0)
      throw FileAccessError(path, std::string("cannot open the file: ") + std::strerror(errno));
    if (S_ISDIR(info.st_mode))
      throw FileAccessError(path, "is a directory, not a surface mesh file");
    if (!S_ISREG(info.st_mode))
      throw FileAccessError(path, "is not a regular file (a device, FIFO or socket): intact reads surface files only");
    if (::access(path.c_str(), R_OK) != 0)
      throw FileAccessError(path, std::string("cannot open the file: ") + std::strerror(errno));
  }
} // namespace intact
