/**
 * @file
 * Gmsh .msh surfaces (2.2 and 4.1, ASCII or binary) through the Gmsh SDK:
 * the triangles of every physical surface, tagged by the physical
 * surface's number (or, in a file without physical surfaces, by the
 * surface entity's).  A module of its own (library intact_gmsh) so that
 * the core does not load Gmsh: loading libgmsh costs a tenth of a second,
 * ten times intact-mesh's whole start-up, so the tools open this library
 * only when they meet a .msh file (through intact_gmsh_read_surface).
 */
#pragma once

#include <intact/io/input_error.h>
#include <intact/mesh/surface_mesh.h>

#include <string>

namespace intact
{
  /**
   * Reads @p path with Gmsh (silenced; Gmsh is initialised and finalised
   * around the call, under a lock, since its state is global).  Throws
   * InputError when Gmsh cannot read it, when it has no triangles, or when
   * a surface element is not a triangle.
   */
  SurfaceMesh
  read_gmsh_surface(const std::string &path);
} // namespace intact

/**
 * read_gmsh_surface() under a name dlsym() can find.  No exception crosses
 * it: the release tools link the core and the C++ runtime statically
 * (applications/CMakeLists.txt), so this library, which brings the shared
 * ones, has a runtime of its own.  A failure returns false with the
 * InputError's line and problem (or another exception's what()).
 */
extern "C" bool
intact_gmsh_read_surface(const std::string &path, intact::SurfaceMesh &surface, std::size_t &line,
                         std::string &problem);
