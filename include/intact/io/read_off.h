/**
 * @file
 * Reading Object File Format surfaces (OFF, and the COFF/NOFF/CNOFF
 * variants with per-vertex colours or normals, which are ignored).
 */
#pragma once

#include <intact/io/input_error.h>
#include <intact/mesh/surface_mesh.h>

#include <string>

namespace intact
{
  /**
   * Reads @p path.  Polygon facets are triangulated without new vertices
   * (triangulate_polygon()); each triangle's tag is the index of the facet
   * it came from.  Comments (#) and blank lines are skipped.
   *
   * @throws InputError naming the file, the line and the element: a missing
   * or unknown header, counts that are missing, negative or larger than
   * the file (nothing is allocated from an unchecked count), a coordinate
   * that is not a finite number, a facet index out of range, a facet that
   * is not planar, and a file that ends early.
   */
  SurfaceMesh
  read_off(const std::string &path);
} // namespace intact
