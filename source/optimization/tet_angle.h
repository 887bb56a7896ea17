/**
 * @file
 * The smallest dihedral angle of a mesh tet: the measure every step of the
 * optimisation selects and judges by.  Private to the library.
 */
#pragma once

#include <intact/geometry/quality.h>
#include <intact/mesh/tet_mesh.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace intact::internal
{
  /// The cosine of the smallest dihedral angle of @p t (min_dihedral_cosine()).
  inline double
  tet_min_dihedral_cosine(const TetMesh &mesh, const TetId t)
  {
    const VertexId *v = mesh.vertices(t);
    return min_dihedral_cosine(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]));
  }

  /// The smallest dihedral angle (degrees) over @p tets; 180 for none.
  inline double
  worst_min_dihedral(const TetMesh &mesh, const std::vector<TetId> &tets)
  {
    if (tets.empty())
      return 180;
    double largest = -1;
    for (const TetId t : tets)
      largest = std::max(largest, tet_min_dihedral_cosine(mesh, t));
    return dihedral_degrees(largest);
  }

  /// The smallest dihedral angle (degrees) of the real tets of @p mesh; 180 for none.
  inline double
  mesh_worst_min_dihedral(const TetMesh &mesh)
  {
    double largest = -1;
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      if (!mesh.is_deleted(t) && !mesh.is_ghost(t))
        largest = std::max(largest, tet_min_dihedral_cosine(mesh, t));
    return dihedral_degrees(largest);
  }

  /// The mean gamma-quality of the real tets of @p mesh; 0 for none.
  inline double
  mesh_mean_gamma(const TetMesh &mesh)
  {
    double sum = 0;
    std::size_t n = 0;
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      if (!mesh.is_deleted(t) && !mesh.is_ghost(t))
        {
          const VertexId *v = mesh.vertices(t);
          sum += gamma_quality(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]));
          ++n;
        }
    return n == 0 ? 0 : sum / double(n);
  }

  /// Has tet @p t a dihedral angle below the angle of cosine @p cos_bound (has_dihedral_below())?
  inline bool
  tet_dihedral_below(const TetMesh &mesh, const TetId t, const double cos_bound)
  {
    const VertexId *v = mesh.vertices(t);
    return has_dihedral_below(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]), cos_bound);
  }

  /// The cosine of an angle in degrees.
  inline double
  cosine_of_degrees(const double degrees)
  {
    return std::cos(degrees * std::numbers::pi / 180.0);
  }
} // namespace intact::internal
