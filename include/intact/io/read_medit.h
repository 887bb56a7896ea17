/**
 * @file
 * MEDIT .mesh surfaces (ASCII, as written by Mmg, Gmsh and TetGen -g): the
 * Vertices and the Triangles, whose reference becomes the tag;
 * Quadrilaterals are split when planar.  Other sections (Edges, Corners,
 * Tetrahedra, ...) are skipped by their declared shape.
 */
#pragma once

#include <intact/io/input_error.h>
#include <intact/mesh/surface_mesh.h>

#include <string>

namespace intact
{
  /// Reads @p path; throws InputError naming the line and the section entry.
  SurfaceMesh
  read_medit(const std::string &path);
} // namespace intact
