#include <intact/geometry/predicates.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/vertex_star.h>
#include <intact/recovery/edge_ring.h>
#include <intact/recovery/recover_face_by_flips.h>
#include <intact/recovery/remove_edge.h>

#include <algorithm>

namespace intact
{
  namespace
  {
    unsigned int
    position(const TetMesh &mesh, const TetId t, const VertexId x)
    {
      unsigned int i = 0;
      while (mesh.vertex(t, i) != x)
        ++i;
      return i;
    }

    /// A real tet with vertices p and q, or invalid_tet.
    TetId
    tet_with_edge(TetMesh &mesh, const VertexId p, const VertexId q, std::vector<TetId> &star)
    {
      star.clear();
      collect_vertex_star(mesh, p, star);
      for (const TetId t : star)
        {
          const auto w = mesh.tet(t);
          if (!mesh.is_ghost(t) && std::find(w.begin(), w.end(), q) != w.end())
            return t;
        }
      return invalid_tet;
    }

    /// The face (a, b, c) if present.
    FaceRef
    find_face(TetMesh &mesh, const VertexId a, const VertexId b, const VertexId c, std::vector<TetId> &star)
    {
      star.clear();
      collect_vertex_star(mesh, a, star);
      for (const TetId t : star)
        {
          const auto w = mesh.tet(t);
          if (std::find(w.begin(), w.end(), b) != w.end() && std::find(w.begin(), w.end(), c) != w.end())
            for (unsigned int f = 0; f < 4; ++f)
              if (w[f] != a && w[f] != b && w[f] != c)
                return make_face(t, f);
        }
      return invalid_face;
    }

    /// Around edge p-q, removes the edge that crosses triangle (p, q, r); true if done.
    bool
    remove_crossing_edge(TetMesh &mesh, const VertexId p, const VertexId q, const VertexId r,
                         std::vector<TetId> &star)
    {
      const TetId start = tet_with_edge(mesh, p, q, star);
      if (start == invalid_tet)
        return false;
      EdgeRing ring;
      if (collect_edge_ring(mesh, start, local_edge(position(mesh, start, p), position(mesh, start, q)), ring, 64,
                            true) != FlipStatus::done)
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
          return remove_edge(mesh, t, local_edge(position(mesh, t, x), position(mesh, t, y))).status ==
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
          if (tet_with_edge(mesh, v[i], v[(i + 1) % 3], star) == invalid_tet)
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
