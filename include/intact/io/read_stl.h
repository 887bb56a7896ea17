/**
 * @file
 * STL surfaces, ASCII and binary.  STL repeats every corner in every
 * triangle: corners with exactly equal coordinates are merged into one
 * vertex (nothing is merged by a tolerance).  In ASCII files each solid
 * gets its own tag; binary files have one tag, 0.
 */
#pragma once

#include <intact/io/input_error.h>
#include <intact/mesh/surface_mesh.h>

#include <string>

namespace intact
{
  /// Reads @p path; throws InputError naming the line (ASCII) or triangle (binary).
  SurfaceMesh
  read_stl(const std::string &path);
} // namespace intact
