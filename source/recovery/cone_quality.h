/**
 * @file
 * How good the cone from one apex over a closed set of inward faces is: the
 * test behind every re-made cavity of the recovery (planar patches, plane
 * flips).  Private to the library.
 */
#pragma once

#include <intact/geometry/predicates.h>
#include <intact/geometry/quality.h>
#include <intact/mesh/tet_mesh.h>

#include <algorithm>
#include <array>
#include <vector>

namespace intact::internal
{
  /**
   * The worst gamma of the tets (f, @p apex) over the faces @p faces
   * (oriented inwards) that do not contain @p apex_id (invalid_vertex for
   * a new point); -1 if one of them is not strictly positive (exact).  If
   * @p violated is given, it lists the faces whose tet is not positive or
   * has gamma below @p min_gamma, and the search does not stop early.
   */
  inline double
  cone_quality(const TetMesh &mesh, const std::vector<std::array<VertexId, 3>> &faces, const Point3 &apex,
               const VertexId apex_id, std::vector<std::size_t> *violated = nullptr, const double min_gamma = 0)
  {
    double worst = 1;
    for (std::size_t i = 0; i < faces.size(); ++i)
      {
        const auto &f = faces[i];
        if (f[0] == apex_id || f[1] == apex_id || f[2] == apex_id)
          continue;
        const Point3 &a = mesh.point(f[0]), &b = mesh.point(f[1]), &c = mesh.point(f[2]);
        if (orient3d(a, b, c, apex) <= 0)
          {
            worst = -1;
            if (!violated)
              return -1;
            violated->push_back(i);
            continue;
          }
        const double g = gamma_quality(a, b, c, apex);
        if (violated && g < min_gamma)
          violated->push_back(i);
        if (worst >= 0)
          worst = std::min(worst, g);
      }
    return worst;
  }
} // namespace intact::internal
