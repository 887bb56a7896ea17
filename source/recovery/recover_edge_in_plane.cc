#include <intact/geometry/predicates.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/mesh/vertex_star.h>
#include <intact/recovery/flip_in_plane.h>
#include <intact/recovery/recover_edge_in_plane.h>
#include <intact/recovery/remove_edge.h>

#include "mesh/orient_replacing.h"

#include <array>

namespace intact
{
  namespace
  {
    using Edge = std::array<VertexId, 2>;

    /// What tracing the segment through its plane found.
    struct Trace
    {
      /// The mesh edges that cross it, in order from u (complete only if
      /// nothing below is set).
      std::vector<Edge> crossed;
      /// A vertex off the plane (for orientations in it).
      VertexId off = invalid_vertex;
      /// A tet whose interior the plane cuts where the segment runs, and
      /// the edge of it that pierces the plane (when found).
      TetId pierced = invalid_tet;
      Edge piercing = {invalid_vertex, invalid_vertex};
      /// The segment passes through a vertex or leaves the mesh.
      bool blocked = false;
    };

    /**
     * The first in-plane face u-a-b that holds the segment's start, as
     * edge a-b; else the tet whose interior the segment enters (in
     * @p trace), or blocked.
     */
    bool
    first_face(TetMesh &mesh, const VertexId u, const VertexId v, Edge &ab, std::vector<TetId> &star, Trace &trace)
    {
      star.clear();
      collect_vertex_star(mesh, u, star);
      for (const TetId t : star)
        {
          if (mesh.is_ghost(t))
            continue;
          const unsigned int iu = mesh.local_index(t, u);
          unsigned int n_zero = 0, zero = 4;
          bool inside = true;
          for (unsigned int j = 0; j < 4 && inside; ++j)
            if (j != iu)
              {
                const int sign = internal::orient_replacing(mesh, t, j, mesh.point(v));
                inside = sign >= 0;
                if (sign == 0)
                  ++n_zero, zero = j;
              }
          if (!inside)
            continue;
          if (n_zero == 0)
            trace.pierced = t;
          trace.blocked = n_zero >= 2; // along an edge: through a vertex
          if (n_zero != 1)
            return false;
          unsigned int n = 0;
          for (unsigned int k = 0; k < 4; ++k)
            if (k != iu && k != zero)
              ab[n++] = mesh.vertex(t, k);
          return true;
        }
      trace.blocked = true;
      return false;
    }

    /// Where the ring of in-plane edge a-b leaves the plane of u, a and b
    /// between two ring vertices on opposite sides: that pair, the piercing edge.
    Edge
    piercing_in_ring(const TetMesh &mesh, const VertexId u, const Edge &ab, const std::vector<VertexId> &ring)
    {
      const std::size_t n = ring.size();
      for (std::size_t i = 0; i < n; ++i)
        {
          const VertexId r = ring[i], s = ring[(i + 1) % n];
          if (r == infinite_vertex || s == infinite_vertex)
            continue;
          const Point3 &pu = mesh.point(u), &pa = mesh.point(ab[0]), &pb = mesh.point(ab[1]);
          if (orient3d(pu, pa, pb, mesh.point(r)) * orient3d(pu, pa, pb, mesh.point(s)) < 0)
            return {r, s};
        }
      return {invalid_vertex, invalid_vertex};
    }

    /// Traces segment u-v through the faces of its plane (see Trace).
    Trace
    trace_segment(TetMesh &mesh, const VertexId u, const VertexId v, std::vector<TetId> &scratch)
    {
      Trace trace;
      Edge ab;
      if (!first_face(mesh, u, v, ab, scratch, trace))
        return trace;
      const Point3 &pu = mesh.point(u), &pv = mesh.point(v);
      VertexId previous = u;
      for (unsigned int step = 0; step < 4096; ++step)
        {
          trace.crossed.push_back(ab);
          const std::vector<VertexId> ring = vertices_around_edge(mesh, ab[0], ab[1], scratch);
          // The other in-plane face on edge a-b, and a point off the plane.
          VertexId c = invalid_vertex;
          for (const VertexId r : ring)
            {
              if (r == infinite_vertex)
                continue;
              if (orient3d(pu, mesh.point(ab[0]), mesh.point(ab[1]), mesh.point(r)) != 0)
                trace.off = r;
              else if (r != previous)
                c = r;
            }
          if (c == invalid_vertex || trace.off == invalid_vertex)
            {
              trace.piercing = piercing_in_ring(mesh, u, ab, ring);
              trace.blocked = trace.piercing[0] == invalid_vertex;
              return trace;
            }
          if (c == v)
            return trace;
          // Which side of line u-v, seen from the off-plane point, c is on.
          const Point3 &q = mesh.point(trace.off);
          const int sc = orient3d(pu, pv, q, mesh.point(c)), sa = orient3d(pu, pv, q, mesh.point(ab[0]));
          if (sc == 0)
            {
              trace.blocked = true; // the segment passes through vertex c
              return trace;
            }
          previous = sc == sa ? ab[0] : ab[1];
          ab = sc == sa ? Edge{c, ab[1]} : Edge{ab[0], c};
        }
      trace.blocked = true;
      return trace;
    }

    /**
     * Removes an edge that pierces the plane where the segment runs, so
     * that the plane is made of faces there again: @p trace's piercing
     * edge, or one of its pierced tet whose ends lie on either side of the
     * plane through @p u, @p v and @p w.
     */
    bool
    unpierce(TetMesh &mesh, const Trace &trace, const VertexId u, const VertexId v, const Point3 *w,
             std::vector<TetId> &scratch)
    {
      std::vector<Edge> edges;
      if (trace.piercing[0] != invalid_vertex)
        edges.push_back(trace.piercing);
      else if (trace.pierced != invalid_tet && w)
        {
          int side[4];
          for (unsigned int k = 0; k < 4; ++k)
            side[k] = orient3d(mesh.point(u), mesh.point(v), *w, mesh.point(mesh.vertex(trace.pierced, k)));
          for (unsigned int i = 0; i < 4; ++i)
            for (unsigned int j = i + 1; j < 4; ++j)
              if (side[i] * side[j] < 0)
                edges.push_back({mesh.vertex(trace.pierced, i), mesh.vertex(trace.pierced, j)});
        }
      for (const Edge &e : edges)
        {
          const TetId t = find_edge_tet(mesh, e[0], e[1], scratch, true);
          if (t != invalid_tet &&
              remove_edge(mesh, t, local_edge(mesh.local_index(t, e[0]), mesh.local_index(t, e[1])), -1.0, 32)
                  .status == FlipStatus::done)
            return true;
        }
      return false;
    }

    /**
     * One flip of an edge crossing the segment.  Without a solver, the
     * paper's edge removal.  With one, flips that take an edge
     * off the segment come first, without new points, then with them.
     * Only then Sloan's edge insertion: any flip, the search starting after
     * the last one's position as his queue does (from the start, a flipped
     * edge that still crosses would be flipped straight back).
     */
    bool
    flip_one(TetMesh &mesh, const VertexId u, const VertexId v, const Trace &trace, FeasibleRegionSolver *solver,
             std::size_t &next, EdgeRecovery &result)
    {
      const Point3 &off = mesh.point(trace.off);
      const auto clears = [&](const VertexId p, const VertexId q) {
        if (p == u || p == v || q == u || q == v)
          return true;
        const int sp = orient3d(mesh.point(u), mesh.point(v), off, mesh.point(p));
        const int sq = orient3d(mesh.point(u), mesh.point(v), off, mesh.point(q));
        return sp * sq >= 0;
      };
      const std::vector<Edge> &crossed = trace.crossed;
      const std::size_t n = crossed.size();
      if (!solver)
        {
          // The paper's local swaps: the first crossing edge that edge
          // removal can take, by its best-quality ring triangulation.
          std::vector<TetId> scratch;
          for (const Edge &e : crossed)
            {
              const TetId t = find_edge_tet(mesh, e[0], e[1], scratch);
              if (t != invalid_tet &&
                  remove_edge(mesh, t, local_edge(mesh.local_index(t, e[0]), mesh.local_index(t, e[1])), -1.0, 32)
                      .status == FlipStatus::done)
                return true;
            }
          return false;
        }
      for (unsigned int pass = 0; pass < 4; ++pass)
        {
          const bool with_points = pass % 2 == 1, reducing = pass < 2;
          for (std::size_t k = 0; k < n; ++k)
            {
              const std::size_t i = reducing ? k : (next + k) % n;
              const PlaneFlip f =
                flip_in_plane(mesh, crossed[i][0], crossed[i][1], mesh.point(u), solver, with_points,
                              reducing ? clears : std::function<bool(VertexId, VertexId)>{});
              result.new_points += f.new_points;
              if (f.done)
                {
                  next = i + 1;
                  return true;
                }
            }
        }
      return false;
    }
  } // namespace

  EdgeRecovery
  recover_edge_in_plane(TetMesh &mesh, const VertexId u, const VertexId v, const unsigned int max_flips,
                        FeasibleRegionSolver *solver, const Point3 *in_plane)
  {
    EdgeRecovery result;
    std::vector<TetId> scratch;
    std::size_t next = 0;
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
        const Trace trace = trace_segment(mesh, u, v, scratch);
        bool progress = false;
        if (trace.blocked)
          {
            result.status = EdgeRecovery::Status::blocked;
            result.reason = "the segment is not crossed only by edges of its plane";
            return result;
          }
        if (trace.pierced != invalid_tet || trace.piercing[0] != invalid_vertex)
          progress = solver && unpierce(mesh, trace, u, v, in_plane, scratch);
        else
          progress = flip_one(mesh, u, v, trace, solver, next, result);
        if (!progress)
          {
            result.reason = trace.crossed.empty() || trace.piercing[0] != invalid_vertex
                              ? "its plane is pierced by an edge that cannot be removed"
                              : "no edge crossing it in its plane can be removed";
            return result;
          }
        ++result.n_flips;
      }
  }
} // namespace intact
