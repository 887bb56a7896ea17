#include <intact/base/exceptions.h>
#include <intact/io/write_atomically.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace intact
{
  namespace
  {
    /// The temporary files being written, for remove_partial_outputs():
    /// fixed slots, since a signal handler may neither lock nor allocate.
    struct PartialFile
    {
      std::atomic<bool> used{false};
      char path[4096] = {};
    };
    std::array<PartialFile, 8> partial_files;

    /// The slot @p path is listed in while it is written, or none if all are taken.
    class Listed
    {
    public:
      explicit Listed(const std::string &path)
      {
        if (path.size() >= sizeof(PartialFile::path))
          return;
        for (PartialFile &f : partial_files)
          {
            bool expected = false;
            if (f.used.load() || !f.used.compare_exchange_strong(expected, true))
              continue;
            std::memcpy(f.path, path.c_str(), path.size() + 1);
            slot = &f;
            return;
          }
      }
      ~Listed()
      {
        if (slot != nullptr)
          slot->used = false;
      }

    private:
      PartialFile *slot = nullptr;
    };

    std::string
    directory_of(const std::string &path)
    {
      const std::size_t slash = path.rfind('/');
      return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
    }

    /// 0666 less the umask, read without umask(), which would change the
    /// process's mask for a moment under other threads' feet.
    mode_t
    default_mode()
    {
      std::ifstream status("/proc/self/status");
      std::string key;
      while (status >> key)
        if (key == "Umask:")
          {
            std::string octal;
            status >> octal;
            return static_cast<mode_t>(0666 & ~std::stoul(octal, nullptr, 8));
          }
      return 0644;
    }
  } // namespace

  void
  remove_partial_outputs() noexcept
  {
    for (PartialFile &f : partial_files)
      if (f.used.load())
        ::unlink(f.path);
  }

  void
  require_writable(const std::string &path)
  {
    struct stat info;
    if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
      throw Error("cannot write '" + path + "': it is a directory");
    const std::string directory = directory_of(path);
    if (::access(directory.c_str(), W_OK | X_OK) != 0)
      throw Error("cannot write '" + path + "': " + std::strerror(errno) + " (directory '" + directory + "')");
  }

  void
  write_atomically(const std::string &path, const std::function<void(std::ostream &)> &write)
  {
    // A short name of its own, not the target's with a suffix: a target
    // name near the system's limit must still be writable.
    std::string temporary = directory_of(path) + "/.intact-XXXXXX";
    const int fd = ::mkstemp(temporary.data());
    if (fd < 0)
      throw Error("cannot write '" + path + "': " + std::strerror(errno));
    const Listed listed(temporary);
    const auto give_up = [&] {
      ::close(fd);
      ::unlink(temporary.c_str());
    };
    try
      {
        // Through the descriptor mkstemp() opened: the stream writes the
        // very file that was created, whatever the directory holds now.
        std::ofstream out("/proc/self/fd/" + std::to_string(fd), std::ios::binary | std::ios::trunc);
        if (!out) // no /proc: the name mkstemp() created, which only this process knows
          out.open(temporary, std::ios::binary | std::ios::trunc);
        if (!out)
          throw Error("cannot write '" + path + "': " + std::strerror(errno));
        write(out);
        out.flush();
        if (!out)
          throw Error("writing '" + path + "' failed (disk full?)");
      }
    catch (...)
      {
        give_up();
        throw;
      }
    if (::fchmod(fd, default_mode()) != 0 || ::close(fd) != 0)
      {
        const std::string why = std::strerror(errno);
        ::unlink(temporary.c_str());
        throw Error("writing '" + path + "' failed: " + why);
      }
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
      {
        const std::string why = std::strerror(errno);
        ::unlink(temporary.c_str());
        throw Error("cannot rename the finished file to '" + path + "': " + why);
      }
  }
} // namespace intact
