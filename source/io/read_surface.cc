#include <intact/io/read_medit.h>
#include <intact/io/read_obj.h>
#include <intact/io/read_off.h>
#include <intact/io/read_ply.h>
#include <intact/io/read_smesh.h>
#include <intact/io/read_stl.h>
#include <intact/io/read_surface.h>

#include <dlfcn.h>

#include <algorithm>
#include <mutex>

namespace intact
{
  namespace
  {
    /// The signature of intact_gmsh_read_surface() (gmsh/read_gmsh_surface.h).
    using GmshReader = bool (*)(const std::string &, SurfaceMesh &, std::size_t &, std::string &);

    /// libintact_gmsh.so's reader, opened once; throws naming @p path if it cannot be loaded.
    GmshReader
    gmsh_reader(const std::string &path)
    {
      static std::mutex lock;
      static GmshReader reader = nullptr;
      const std::lock_guard<std::mutex> guard(lock);
      if (reader == nullptr)
        {
          // Beside libintact first (a consumer's run path does not reach a
          // dlopen() made from inside libintact), then by the loader's search
          // (the static tools, whose own run path names it).
          void *library = nullptr;
          Dl_info self;
          if (::dladdr(reinterpret_cast<void *>(&read_surface), &self) != 0 && self.dli_fname != nullptr)
            {
              const std::string here = self.dli_fname;
              const std::size_t slash = here.rfind('/');
              if (slash != std::string::npos)
                library = ::dlopen((here.substr(0, slash + 1) + "libintact_gmsh.so").c_str(), RTLD_NOW | RTLD_LOCAL);
            }
          if (library == nullptr)
            library = ::dlopen("libintact_gmsh.so", RTLD_NOW | RTLD_LOCAL);
          if (library != nullptr)
            reader = reinterpret_cast<GmshReader>(::dlsym(library, "intact_gmsh_read_surface"));
          if (reader == nullptr)
            {
              const char *why = ::dlerror();
              throw InputError(path, 0,
                               std::string("cannot read .msh files: the Gmsh reader libintact_gmsh.so is not "
                                           "loadable (") +
                                 (why ? why : "no reader in it") + ")");
            }
        }
      return reader;
    }

    SurfaceMesh
    read_msh(const std::string &path)
    {
      require_regular_file(path);
      SurfaceMesh surface;
      std::size_t line = 0;
      std::string problem;
      if (!gmsh_reader(path)(path, surface, line, problem))
        throw InputError(path, line, problem);
      return surface;
    }
  } // namespace

  SurfaceMesh
  read_surface(const std::string &path)
  {
    const std::size_t dot = path.rfind('.');
    const std::size_t slash = path.rfind('/');
    std::string extension = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? ""
                                                                                                     : path.substr(dot);
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".off")
      return read_off(path);
    if (extension == ".obj")
      return read_obj(path);
    if (extension == ".stl")
      return read_stl(path);
    if (extension == ".smesh")
      return read_smesh(path);
    if (extension == ".poly")
      return read_poly(path);
    if (extension == ".ply")
      return read_ply(path);
    if (extension == ".mesh")
      return read_medit(path);
    if (extension == ".msh")
      return read_msh(path);
    throw InputError(path, 0,
                     "unknown surface format " + (extension.empty() ? std::string("(no extension)")
                                                                    : "'" + extension.substr(0, 16) + "'") +
                       ": intact reads .off, .obj, .stl, .ply, .mesh, .smesh, .poly and .msh");
  }
} // namespace intact
