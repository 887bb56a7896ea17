#include <intact/geometry/predicates.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/mesh/edge_ring.h>
#include <intact/recovery/recover_face_by_flips.h>
#include <intact/recovery/remove_edge.h>

#include <algorithm>

namespace intact
{
  namespace
  {
    /// Around edge p-q, removes the edge that crosses triangle (p, q, r); true if done.
    bool
    remove_crossing_edge(TetMesh &mesh, const VertexId p, const VertexId q, const VertexId r,
                         std::vector<TetId> &star)
    {
      const TetId start = find_edge_tet(mesh, p, q, star, true);
      if (start == invalid_tet)
        return false;
      EdgeRing ring;
      if (collect_edge_ring(mesh, start, local_edge(mesh.local_index(start, p), mesh.local_index(start, q)), ring, 64,
                            true) != EdgeRingStatus::complete)
        return false; // a hull edge: its wedge toward r may be outside the mesh
      auto pt = [&](VertexId x) -> const Point3 & { return mesh.point(x); };
      for (std::size_t i = 0; i < ring.tets.size(); ++i)
        {
          const TetId t = ring.tets[i];
          VertexId x = invalid_vertex, y = invalid_vertex;
          for (unsigned int k = 0; k < 4; ++k)
            if (mesh.vertex(t, k) != p && mesh.vertex(t, k) != q)
              (x == invalid_vertex ? x : y) = mesh.vertex(t, k);
          // The plane of the triangle must separate x and y, and r must be in
          // this wedge (not the opposite one).
          const int sx = orient3d(pt(p), pt(q), pt(r), pt(x)), sy = orient3d(pt(p), pt(q), pt(r), pt(y));
          if (sx * sy >= 0)
            continue;
          if (orient3d(pt(p), pt(q), pt(x), pt(r)) != orient3d(pt(p), pt(q), pt(x), pt(y)) ||
              orient3d(pt(p), pt(q), pt(y), pt(r)) != orient3d(pt(p), pt(q), pt(y), pt(x)))
            continue;
          return remove_edge(mesh, t, local_edge(mesh.local_index(t, x), mesh.local_index(t, y))).status ==
                 FlipStatus::done;
        }
      return false;
    }
  } // namespace

  FaceRecovery
  recover_face_by_flips(TetMesh &mesh, const VertexId a, const VertexId b, const VertexId c,
                        const unsigned int max_flips)
  {
    FaceRecovery result;
    std::vector<TetId> star;
    const VertexId v[3] = {a, b, c};
    while (true)
      {
        if (const FaceRef f = find_face(mesh, a, b, c, star); f != invalid_face)
          {
            set_face_constrained(mesh, f);
            result.status = FaceRecovery::Status::recovered;
            return result;
          }
        for (unsigned int i = 0; i < 3; ++i)
          if (find_edge_tet(mesh, v[i], v[(i + 1) % 3], star, true) == invalid_tet)
            {
              result.status = FaceRecovery::Status::missing_edge;
              result.reason = "edge " + std::to_string(v[i]) + "-" + std::to_string(v[(i + 1) % 3]) + " is missing";
              return result;
            }
        if (result.n_flips >= max_flips)
          {
            result.reason = "gave up after " + std::to_string(max_flips) + " flips";
            return result;
          }
        bool progress = false;
        for (unsigned int i = 0; i < 3 && !progress; ++i)
          progress = remove_crossing_edge(mesh, v[i], v[(i + 1) % 3], v[(i + 2) % 3], star);
        if (!progress)
          {
            result.reason = "no edge crossing the triangle can be removed";
            return result;
          }
        ++result.n_flips;
      }
  }
} // namespace intact
