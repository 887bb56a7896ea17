/**
 * @file
 * The smallest dihedral angle of a mesh tet: the measure every step of the
 * optimisation selects and judges by.  Private to the library.
 */
#pragma once

#include <intact/geometry/quality.h>
#include <intact/mesh/tet_mesh.h>

namespace intact::internal
{
  inline double
  tet_min_dihedral(const TetMesh &mesh, const TetId t)
  {
    const VertexId *v = mesh.vertices(t);
    return min_dihedral_angle(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]));
  }
} // namespace intact::internal
