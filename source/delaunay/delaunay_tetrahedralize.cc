#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/delaunay/insert_point.h>
#include <intact/delaunay/spatial_sort.h>
#include <intact/geometry/predicates.h>
#include <intact/mesh/renumber_vertices.h>
#include <intact/mesh/vertex_star.h>

#include "delaunay/cavity.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace intact
{
  namespace
  {
    void
    reject_non_finite(const std::vector<Point3> &points)
    {
      for (std::size_t i = 0; i < points.size(); ++i)
        if (!std::isfinite(points[i][0]) || !std::isfinite(points[i][1]) || !std::isfinite(points[i][2]))
          throw InvalidPointError(i, points[i]);
    }

    std::size_t
    count_distinct(const std::vector<Point3> &points)
    {
      std::vector<Point3> sorted = points;
      std::sort(sorted.begin(), sorted.end(), lexicographically_less);
      return static_cast<std::size_t>(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
    }

    /**
     * Positions in @p order of four affinely independent points: the first
     * point, the first different one, the first not collinear with them,
     * the first not coplanar with those three.
     */
    std::array<std::size_t, 4>
    find_initial_tet(const std::vector<Point3> &points, const std::vector<std::uint32_t> &order)
    {
      const std::size_t n = order.size();
      auto p = [&](std::size_t i) -> const Point3 & { return points[order[i]]; };
      std::array<std::size_t, 4> s{0, n, n, n};
      std::size_t i = 1;
      while (i < n && p(i) == p(0))
        ++i;
      s[1] = i;
      while (i < n && collinear(p(0), p(s[1]), p(i)))
        ++i;
      s[2] = i;
      while (i < n && orient3d(p(0), p(s[1]), p(s[2]), p(i)) == 0)
        ++i;
      s[3] = i;
      if (n == 0 || s[3] >= n)
        {
          const std::size_t distinct = count_distinct(points);
          const char *why = distinct < 4 ? "fewer than four distinct points"
                            : s[2] >= n  ? "all points are collinear"
                                         : "all points are coplanar";
          throw DegenerateInputError(points.size(), distinct, why);
        }
      return s;
    }

    /// The first tet and the four ghosts on its faces.
    TetId
    make_initial_tet(TetMesh &mesh, std::array<VertexId, 4> v)
    {
      if (orient3d(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3])) < 0)
        std::swap(v[2], v[3]);
      const TetId t = mesh.create_tet(v[0], v[1], v[2], v[3]);
      TetId ghost[4];
      for (unsigned int f = 0; f < 4; ++f)
        {
          std::array<VertexId, 4> g = v;
          g[f] = infinite_vertex;
          std::swap(g[(f + 1) & 3u], g[(f + 2) & 3u]); // the other side of face f
          ghost[f] = mesh.create_tet(g[0], g[1], g[2], g[3]);
          mesh.link(make_face(t, f), make_face(ghost[f], f));
          mesh.set_vertex_tet(v[f], t);
        }
      // Ghosts f and g share the edge of t's face opposite neither; in ghost
      // f that face is the one opposite the vertex in position g.
      for (unsigned int f = 0; f < 4; ++f)
        for (unsigned int g = f + 1; g < 4; ++g)
          {
            const VertexId vg = v[g], vf = v[f];
            unsigned int in_f = 0, in_g = 0;
            while (mesh.vertex(ghost[f], in_f) != vg)
              ++in_f;
            while (mesh.vertex(ghost[g], in_g) != vf)
              ++in_g;
            mesh.link(make_face(ghost[f], in_f), make_face(ghost[g], in_g));
          }
      return t;
    }

    /// Makes each duplicate group keep its lowest input index.
    void
    keep_lowest_index(TetMesh &mesh, std::vector<DuplicatePoint> &duplicates)
    {
      for (DuplicatePoint &d : duplicates)
        if (d.index < d.original)
          {
            relabel_vertex(mesh, static_cast<VertexId>(d.original), static_cast<VertexId>(d.index));
            // Every other member of the group now points at the new keeper.
            const std::size_t old_keeper = d.original;
            for (DuplicatePoint &e : duplicates)
              if (e.original == old_keeper)
                e.original = d.index;
            d.original = d.index;
            d.index = old_keeper;
          }
      std::sort(duplicates.begin(), duplicates.end(),
                [](const DuplicatePoint &a, const DuplicatePoint &b) { return a.index < b.index; });
    }
  } // namespace

  DelaunayResult
  delaunay_tetrahedralize(const std::vector<Point3> &points, const DelaunayOptions &options)
  {
    reject_non_finite(points);
    std::vector<std::uint32_t> order;
    if (options.spatial_sort)
      order = spatial_sort_order(points);
    else
      {
        order.resize(points.size());
        std::iota(order.begin(), order.end(), 0u);
      }
    const std::array<std::size_t, 4> first = find_initial_tet(points, order);

    DelaunayResult result;
    TetMesh &mesh = result.mesh;
    // Uniform random points give about 6.75 tets per point; a little more
    // than that avoids one growth step of the largest arrays.
    mesh.reserve(points.size(), points.size() * 68 / 10 + 1024);
    // Vertex i of the mesh under construction is point order[i]: points of
    // neighbouring tets are then close in memory.  The ids are turned back
    // into input indices at the end.
    for (const std::uint32_t i : order)
      mesh.add_vertex(points[i]);
    TetId hint = make_initial_tet(mesh,
                                  {static_cast<VertexId>(first[0]), static_cast<VertexId>(first[1]),
                                   static_cast<VertexId>(first[2]), static_cast<VertexId>(first[3])});

    InsertWorkspace workspace;
    workspace.maintain_vertex_tets = false; // recomputed by renumber_vertices()
    internal::use_box_filters(workspace, points);
    const std::size_t n = order.size();
    for (std::size_t i = 0; i < n; ++i)
      {
        if (i == first[0] || i == first[1] || i == first[2] || i == first[3])
          continue;
        const InsertResult r = insert_point(mesh, static_cast<VertexId>(i), hint, workspace);
        hint = r.new_tet;
        result.n_tets_removed += r.n_removed;
        result.n_tets_created += r.n_created;
        result.n_walk_steps += r.n_walk_steps;
        if (r.status == InsertResult::Status::duplicate)
          result.duplicates.push_back({order[i], order[r.existing_vertex], points[order[i]]});
        if (options.progress && (i & 0xFFFF) == 0)
          options.progress(i, n);
      }
    renumber_vertices(mesh, std::vector<VertexId>(order.begin(), order.end()));
    keep_lowest_index(mesh, result.duplicates);
    if (options.duplicates == DuplicatePolicy::reject && !result.duplicates.empty())
      throw DuplicatePointError(std::move(result.duplicates));
    if (options.progress)
      options.progress(n, n);
    return result;
  }
} // namespace intact
