/**
 * @file
 * One reader for every surface format intact takes, chosen by the file's
 * extension (in any case): OFF, OBJ, STL, PLY, MEDIT, TetGen .smesh and
 * .poly, and Gmsh .msh through the library intact_gmsh.
 */
#pragma once

#include <intact/io/input_error.h>
#include <intact/mesh/surface_mesh.h>

#include <string>

namespace intact
{
  /**
   * Reads @p path by its extension (.off, .obj, .stl, .ply, .mesh, .smesh,
   * .poly or .msh).  A .msh file is read by libintact_gmsh.so, opened on
   * first use only (loading Gmsh costs a tenth of a second), with its
   * safeguards (gmsh/read_gmsh_surface.h): never as a Gmsh script, and a
   * crash of the Gmsh SDK contained in a child process.
   *
   * Throws FileAccessError when the file cannot be opened (missing,
   * unreadable, a directory), InputError naming the file, the line and the
   * element when its contents are not a surface of that format, or when
   * the format is unknown or the Gmsh library cannot be loaded.
   */
  SurfaceMesh
  read_surface(const std::string &path);
} // namespace intact
