#include <intact/base/exceptions.h>
#include <intact/io/write_atomically.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <unistd.h>

namespace intact
{
  void
  write_atomically(const std::string &path, const std::function<void(std::ostream &)> &write)
  {
    const std::string temporary = path + ".part-" + std::to_string(::getpid());
    {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      if (!out)
        throw Error("cannot write '" + path + "': " + std::strerror(errno));
      try
        {
          write(out);
          out.flush();
        }
      catch (...)
        {
          out.close();
          std::remove(temporary.c_str());
          throw;
        }
      if (!out)
        {
          out.close();
          std::remove(temporary.c_str());
          throw Error("writing '" + path + "' failed (disk full?)");
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
      {
        const std::string why = std::strerror(errno);
        std::remove(temporary.c_str());
        throw Error("cannot rename the finished file to '" + path + "': " + why);
      }
  }
} // namespace intact
