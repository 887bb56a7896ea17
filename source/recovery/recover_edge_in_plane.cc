#include <intact/geometry/predicates.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/edge_ring.h>
#include <intact/mesh/find_simplex.h>
#include <intact/mesh/vertex_star.h>
#include <intact/recovery/recover_edge_in_plane.h>
#include <intact/recovery/remove_edge.h>

#include "mesh/orient_replacing.h"

#include <array>

namespace intact
{
  namespace
  {
    using Edge = std::array<VertexId, 2>;

    /// The first in-plane face u-a-b that holds the segment's start; false if none.
    bool
    first_face(TetMesh &mesh, const VertexId u, const VertexId v, Edge &ab, std::vector<TetId> &star)
    {
      star.clear();
      collect_vertex_star(mesh, u, star);
      for (const TetId t : star)
        {
          if (mesh.is_ghost(t))
            continue;
          const unsigned int iu = mesh.local_index(t, u);
          int sign[4] = {0, 0, 0, 0};
          unsigned int n_zero = 0, zero = 4;
          bool inside = true;
          for (unsigned int j = 0; j < 4 && inside; ++j)
            if (j != iu)
              {
                sign[j] = internal::orient_replacing(mesh, t, j, mesh.point(v));
                inside = sign[j] >= 0;
                if (sign[j] == 0)
                  ++n_zero, zero = j;
              }
          if (!inside || n_zero != 1)
            continue;
          unsigned int n = 0;
          for (unsigned int k = 0; k < 4; ++k)
            if (k != iu && k != zero)
              ab[n++] = mesh.vertex(t, k);
          return true;
        }
      return false;
    }

    /**
     * The mesh edges that cross segment u-v, in order from u, when u-v lies
     * in a plane of mesh faces; empty if it does not (or passes a vertex).
     */
    std::vector<Edge>
    crossings(TetMesh &mesh, const VertexId u, const VertexId v, std::vector<TetId> &scratch)
    {
      std::vector<Edge> out;
      Edge ab;
      if (!first_face(mesh, u, v, ab, scratch))
        return out;
      const Point3 &pu = mesh.point(u), &pv = mesh.point(v);
      VertexId previous = u;
      for (unsigned int step = 0; step < 4096; ++step)
        {
          out.push_back(ab);
          const std::vector<VertexId> ring = vertices_around_edge(mesh, ab[0], ab[1], scratch);
          if (ring.empty())
            return {};
          // The other in-plane face on edge a-b, and a point off the plane.
          VertexId c = invalid_vertex, off = invalid_vertex;
          for (const VertexId r : ring)
            {
              if (r == infinite_vertex)
                continue;
              if (orient3d(pu, mesh.point(ab[0]), mesh.point(ab[1]), mesh.point(r)) != 0)
                off = r;
              else if (r != previous)
                c = r;
            }
          if (c == invalid_vertex || off == invalid_vertex)
            return {};
          if (c == v)
            return out;
          // Which side of line u-v, seen from the off-plane point, c is on.
          const Point3 &q = mesh.point(off);
          const int sc = orient3d(pu, pv, q, mesh.point(c)), sa = orient3d(pu, pv, q, mesh.point(ab[0]));
          if (sc == 0)
            return {}; // the segment passes through vertex c
          previous = sc == sa ? ab[0] : ab[1];
          ab = sc == sa ? Edge{c, ab[1]} : Edge{ab[0], c};
        }
      return {};
    }
  } // namespace

  EdgeRecovery
  recover_edge_in_plane(TetMesh &mesh, const VertexId u, const VertexId v, const unsigned int max_flips)
  {
    EdgeRecovery result;
    std::vector<TetId> scratch;
    while (true)
      {
        if (mark_edge_constrained(mesh, u, v, scratch))
          {
            result.status = EdgeRecovery::Status::recovered;
            return result;
          }
        if (result.n_flips >= max_flips)
          {
            result.reason = "gave up after " + std::to_string(max_flips) + " flips";
            return result;
          }
        const std::vector<Edge> crossed = crossings(mesh, u, v, scratch);
        if (crossed.empty())
          {
            result.status = EdgeRecovery::Status::blocked;
            result.reason = "the segment is not crossed only by edges of its plane";
            return result;
          }
        bool progress = false;
        for (const Edge &e : crossed)
          {
            const TetId t = find_edge_tet(mesh, e[0], e[1], scratch);
            if (t != invalid_tet &&
                remove_edge(mesh, t, local_edge(mesh.local_index(t, e[0]), mesh.local_index(t, e[1])), -1.0, 32)
                    .status == FlipStatus::done)
              {
                progress = true;
                break;
              }
          }
        if (!progress)
          {
            result.reason = "no edge crossing it in its plane can be removed";
            return result;
          }
        ++result.n_flips;
      }
  }
} // namespace intact
