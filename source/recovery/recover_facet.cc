#include <intact/mesh/constraints.h>
#include <intact/mesh/edge_ring.h>
#include <intact/mesh/find_simplex.h>
#include <intact/recovery/recover_facet.h>
#include <intact/recovery/split_edge.h>

#include "recovery/facet_plane.h"

#include <algorithm>
#include <map>

namespace intact
{
  namespace
  {
    using internal::FacetPlane;
    using DirectedEdge = std::pair<VertexId, VertexId>;

    struct Tiling
    {
      bool complete = false;
      std::vector<std::array<VertexId, 3>> faces;
      DirectedEdge stuck{invalid_vertex, invalid_vertex};
    };

    /**
     * Grows the triangle's subfaces from its boundary: an open directed
     * edge x->y has the unfilled part of the triangle on its left.
     */
    Tiling
    find_tiling(TetMesh &mesh, const std::vector<VertexId> &points, const FacetPlane &plane,
                const std::vector<DirectedEdge> &boundary, const std::array<std::vector<VertexId>, 3> &chains,
                std::vector<TetId> &scratch)
    {
      // A tile of both ends of an edge's chain and a point of that chain
      // is a sliver along the whole edge: the edge is a mesh edge, and its
      // Steiner point was put a hair beside it (rounding).  Suppression
      // cannot undo it (boot.obj), so it is never a piece.  Slivers along
      // part of a chain are fine: there the chain bends into the triangle.
      auto spans_a_chain = [&](VertexId x, VertexId y, VertexId z) {
        const std::array<VertexId, 3> tile{x, y, z};
        auto in = [](const auto &list, VertexId v) { return std::find(list.begin(), list.end(), v) != list.end(); };
        for (const auto &c : chains)
          if (c.size() > 2 && in(tile, c.front()) && in(tile, c.back()) &&
              std::all_of(tile.begin(), tile.end(), [&](VertexId v) { return in(c, v); }))
            return true;
        return false;
      };
      Tiling tiling;
      std::map<DirectedEdge, bool> open;
      std::vector<DirectedEdge> stack(boundary.rbegin(), boundary.rend());
      for (const auto &e : boundary)
        open[e] = true;
      auto on_facet = [&](VertexId z) { return std::binary_search(points.begin(), points.end(), z); };
      auto is_open = [&](const DirectedEdge &e) {
        const auto it = open.find(e);
        return it != open.end() && it->second;
      };
      const std::size_t max_faces = 2 * points.size() + 4;
      while (!stack.empty())
        {
          const DirectedEdge e = stack.back();
          stack.pop_back();
          if (!is_open(e))
            continue;
          const auto [x, y] = e;
          VertexId best = invalid_vertex;
          int best_closes = -1;
          for (const VertexId z : vertices_around_edge(mesh, x, y, scratch))
            if (z != infinite_vertex && on_facet(z) && !spans_a_chain(x, y, z) &&
                plane.side2d(mesh.point(x), mesh.point(y), mesh.point(z)) > 0)
              {
                const int closes = int(is_open({y, z})) + int(is_open({z, x}));
                if (closes > best_closes)
                  best = z, best_closes = closes;
              }
          if (best == invalid_vertex || tiling.faces.size() == max_faces)
            {
              tiling.stuck = e;
              return tiling;
            }
          open[e] = false;
          tiling.faces.push_back({x, y, best});
          for (const DirectedEdge &side : {DirectedEdge{y, best}, DirectedEdge{best, x}})
            if (is_open(side))
              open[side] = false;
            else
              {
                const DirectedEdge inner{side.second, side.first};
                if (open.count(inner))
                  {
                    tiling.stuck = inner; // the same side filled twice: the faces overlap
                    return tiling;
                  }
                open[inner] = true;
                stack.push_back(inner);
              }
        }
      tiling.complete = true;
      return tiling;
    }

    /// A place for the next face Steiner point beside open edge x->y.
    struct Candidate
    {
      /// The mesh edge (p, q) that crosses the triangle there, if found.
      VertexId p = invalid_vertex, q = invalid_vertex;
      /// The crossing point on p-q.
      Point3 crossing{0, 0, 0};
      /// A point of the triangle strictly inside tet (x, y, p, q), or
      /// beside x->y when no crossing was found; barycentric.
      std::array<double, 3> inside{0, 0, 0};
    };

    std::array<double, 3>
    kept_inside(std::array<double, 3> l)
    {
      constexpr double margin = 1e-9;
      for (double &c : l)
        c = std::max(c, margin);
      const double s = l[0] + l[1] + l[2];
      return {l[0] / s, l[1] / s, l[2] / s};
    }

    /// Where a mesh edge around x->y crosses the triangle on its inner side.
    Candidate
    next_steiner_point(TetMesh &mesh, const FacetPlane &plane, const std::vector<VertexId> &points, const VertexId x,
                       const VertexId y, unsigned int &n_fallback, std::vector<TetId> &scratch)
    {
      Candidate c;
      const auto ring = vertices_around_edge(mesh, x, y, scratch);
      auto distance = [&](const Point3 &p) {
        const auto &a = plane.corners[0], &b = plane.corners[1], &d = plane.corners[2];
        const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]},
                     w[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
        return w[0] * (u[1] * v[2] - u[2] * v[1]) + w[1] * (u[2] * v[0] - u[0] * v[2]) +
               w[2] * (u[0] * v[1] - u[1] * v[0]);
      };
      const auto lx = plane.barycentric(mesh.point(x)), ly = plane.barycentric(mesh.point(y));
      for (std::size_t i = 0; i < ring.size(); ++i)
        {
          const VertexId p = ring[i], q = ring[(i + 1) % ring.size()];
          // Points of the facet lie on it only up to rounding: an edge
          // from one of them does not cross it.
          if (p == infinite_vertex || q == infinite_vertex || std::binary_search(points.begin(), points.end(), p) ||
              std::binary_search(points.begin(), points.end(), q))
            continue;
          const int sp = plane.side3d(mesh.point(p)), sq = plane.side3d(mesh.point(q));
          if (sp * sq >= 0)
            continue;
          const Point3 &a = mesh.point(p), &b = mesh.point(q);
          const double da = distance(a), db = distance(b), t = da / (da - db);
          const Point3 X{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
          const auto l = plane.barycentric(X);
          if (plane.side2d(mesh.point(x), mesh.point(y), X) <= 0 || !(l[0] > 0 && l[1] > 0 && l[2] > 0))
            continue;
          c.p = p, c.q = q, c.crossing = X;
          // The centroid of the section (x, y, X) of tet (x, y, p, q).
          for (unsigned int k = 0; k < 3; ++k)
            c.inside[k] = (lx[k] + ly[k] + l[k]) / 3;
          c.inside = kept_inside(c.inside);
          return c;
        }
      // No crossing found: the facet's points are coplanar only up to
      // rounding, and near them the signs above are noise.  A point beside
      // x->y towards the centroid, closer each time this edge stays stuck.
      const double f = 0.3 / (1.0 + n_fallback++);
      for (unsigned int k = 0; k < 3; ++k)
        c.inside[k] = (1 - f) * 0.5 * (lx[k] + ly[k]) + f / 3;
      c.inside = kept_inside(c.inside);
      return c;
    }
  } // namespace

  FacetRecovery
  recover_facet(TetMesh &mesh, BoundaryConstraints &bc, const SurfaceMesh &surface, const std::uint32_t facet,
                InsertWorkspace &workspace, const unsigned int max_steiner)
  {
    FacetRecovery result;
    const auto &tri = surface.triangles[facet];
    const FacetPlane plane(surface.points[tri[0]], surface.points[tri[1]], surface.points[tri[2]]);
    std::vector<DirectedEdge> boundary;
    std::array<std::vector<VertexId>, 3> chains;
    for (unsigned int k = 0; k < 3; ++k)
      {
        chains[k] = bc.chain(bc.facet_edges[facet][k]);
        const auto &chain = chains[k];
        const bool forward = chain.front() == tri[k];
        for (std::size_t i = 0; i + 1 < chain.size(); ++i)
          boundary.push_back(forward ? DirectedEdge{chain[i], chain[i + 1]}
                                     : DirectedEdge{chain[chain.size() - 1 - i], chain[chain.size() - 2 - i]});
      }
    std::vector<TetId> scratch;
    unsigned int n_fallback = 0;
    const bool respected = workspace.respect_constraints;
    workspace.respect_constraints = true;
    for (;;)
      {
        const std::vector<VertexId> points = bc.facet_points(surface, facet);
        const Tiling tiling = find_tiling(mesh, points, plane, boundary, chains, scratch);
        if (tiling.complete)
          {
            for (const auto &f : tiling.faces)
              {
                set_face_constrained(mesh, find_face(mesh, f[0], f[1], f[2], scratch));
                bc.subfaces[make_face_key(f[0], f[1], f[2])] = facet;
              }
            // A Steiner point the subfaces do not use was put beside the
            // triangle, not on it: it is no boundary point (an interior
            // vertex, or an exterior one that leaves with the exterior).
            auto used = [&](VertexId v) {
              for (const auto &f : tiling.faces)
                if (f[0] == v || f[1] == v || f[2] == v)
                  return true;
              return false;
            };
            for (const VertexId v : std::vector<VertexId>(bc.facet_steiner[facet]))
              if (!used(v))
                {
                  std::erase(bc.facet_steiner[facet], v);
                  bc.steiner[bc.steiner_of_vertex.at(v)].state = SteinerState::interior;
                }
            result.recovered = true;
            result.n_subfaces = static_cast<unsigned int>(tiling.faces.size());
            break;
          }
        if (result.n_steiner == max_steiner)
          {
            result.reason = "more than " + std::to_string(max_steiner) + " Steiner points on one triangle";
            break;
          }
        const auto [x, y] = tiling.stuck;
        const Candidate next = next_steiner_point(mesh, plane, points, x, y, n_fallback, scratch);
        // First the crossing point itself, splitting the crossing edge; else
        // a Delaunay insertion inside the crossed tet.
        VertexId s = invalid_vertex;
        bool inserted = false;
        if (next.p != invalid_vertex)
          {
            s = mesh.add_vertex(next.crossing);
            inserted = split_edge(mesh, next.p, next.q, s);
          }
        std::array<double, 3> l = next.inside;
        if (s == invalid_vertex)
          s = mesh.add_vertex(plane.at(l));
        for (unsigned int attempt = 0; attempt < 8 && !inserted; ++attempt)
          {
            if (attempt > 0) // towards the centroid: off a plane of the mesh that blocked it
              for (double &c : l)
                c = 0.85 * c + 0.05;
            mesh.set_point(s, plane.at(l));
            inserted = insert_point(mesh, s, mesh.vertex_tet(x), workspace).status == InsertResult::Status::inserted;
          }
        if (!inserted)
          {
            result.reason = "no Steiner point could be inserted beside subsegment " + std::to_string(x) + "-" +
                            std::to_string(y) + " without breaking a constraint";
            break; // vertex s stays unused
          }
        bc.add_steiner(s, SteinerKind::face, facet);
        bc.facet_steiner[facet].push_back(s);
        ++result.n_steiner;
      }
    workspace.respect_constraints = respected;
    return result;
  }
} // namespace intact
