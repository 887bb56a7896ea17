// The tools' reader of every input format: the core's read_surface(), and
// for Gmsh .msh files the intact_gmsh library, opened only then (loading
// Gmsh costs 0.1 s, ten times the tools' start-up without it).
#pragma once

#include <intact/io/input_error.h>
#include <intact/io/read_obj.h>

#include <dlfcn.h>

#include <string>

namespace intact::tools
{
  inline SurfaceMesh
  read_any_surface(const std::string &path)
  {
    if (path.size() < 4 || path.compare(path.size() - 4, 4, ".msh") != 0)
      return read_surface(path);
    using Reader = bool (*)(const std::string &, SurfaceMesh &, std::size_t &, std::string &);
    static Reader reader = nullptr;
    if (reader == nullptr)
      {
        void *library = dlopen("libintact_gmsh.so", RTLD_NOW | RTLD_LOCAL);
        if (library != nullptr)
          reader = reinterpret_cast<Reader>(dlsym(library, "intact_gmsh_read_surface"));
        if (reader == nullptr)
          throw InputError(path, 0, std::string("cannot read .msh files: the Gmsh reader libintact_gmsh.so is "
                                                "not loadable (") + dlerror() + ")");
      }
    SurfaceMesh surface;
    std::size_t line = 0;
    std::string problem;
    if (!reader(path, surface, line, problem))
      throw InputError(path, line, problem);
    return surface;
  }
} // namespace intact::tools
