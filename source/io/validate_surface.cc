#include <intact/base/exceptions.h>
#include <intact/geometry/predicates.h>
#include <intact/io/find_self_intersections.h>
#include <intact/io/validate_surface.h>
#include <intact/recovery/boundary_constraints.h>

#include "io/surface_checks.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace intact
{
  namespace
  {
    std::string
    triangle_text(const SurfaceMesh &s, const std::size_t k)
    {
      const auto &t = s.triangles[k];
      std::string text = "triangle " + std::to_string(k) + " (" + std::to_string(t[0]) + " " +
                         std::to_string(t[1]) + " " + std::to_string(t[2]) + ")";
      if (!s.polygon_of.empty())
        text += " from facet " + std::to_string(s.polygon_of[k]);
      return text;
    }
  } // namespace

  SurfaceValidation
  find_crossing_triangles(const SurfaceMesh &s, const std::size_t max_reported)
  {
    SurfaceValidation v;
    std::size_t n_pairs = 0;
    for (const TrianglePair &p : find_self_intersections(s, max_reported, n_pairs))
      v.errors.push_back({SurfaceProblem::Kind::self_intersection,
                          "self-intersection: " + triangle_text(s, p.first) + " and " + triangle_text(s, p.second) +
                            " at " + to_string(s.points[s.triangles[p.first][0]]) + " cross each other"});
    v.n_errors = n_pairs;
    return v;
  }

  SurfaceValidation
  validate_surface(SurfaceMesh &s, const std::size_t max_reported, const bool self_intersections)
  {
    SurfaceValidation v;
    auto error = [&](SurfaceProblem::Kind kind, const std::string &m) {
      if (v.n_errors++ < max_reported)
        v.errors.push_back({kind, m});
    };
    auto warning = [&](SurfaceProblem::Kind kind, const std::string &m) {
      if (v.n_warnings++ < max_reported)
        v.warnings.push_back({kind, m});
    };
    using K = SurfaceProblem::Kind;
    for (std::size_t i = 0; i < s.points.size(); ++i)
      if (!std::isfinite(s.points[i][0]) || !std::isfinite(s.points[i][1]) || !std::isfinite(s.points[i][2]))
        error(K::non_finite_vertex, "vertex " + std::to_string(i) + " has a non-finite coordinate " +
                                      to_string(s.points[i]));
    for (std::size_t k = 0; k < s.triangles.size(); ++k)
      for (const VertexId x : s.triangles[k])
        if (x >= s.points.size())
          error(K::index_out_of_range, triangle_text(s, k) + " names vertex " + std::to_string(x) + " of " +
                                         std::to_string(s.points.size()));
    if (!v.valid())
      return v; // nothing below can be evaluated

    // Exact duplicates: merged into the lowest index.
    std::map<Point3, VertexId> first;
    std::vector<VertexId> to(s.points.size());
    for (VertexId i = 0; i < s.points.size(); ++i)
      {
        const auto [it, fresh] = first.emplace(s.points[i], i);
        to[i] = it->second;
        if (!fresh)
          warning(K::duplicate_vertex, "vertex " + std::to_string(i) + " at " + to_string(s.points[i]) +
                                         " repeats vertex " + std::to_string(it->second) + ": merged");
      }
    // The merged vertices leave the list (later ones move down), so that
    // the mesher never sees two equal points.
    std::vector<VertexId> compact(s.points.size(), invalid_vertex);
    std::vector<Point3> kept;
    for (VertexId i = 0; i < s.points.size(); ++i)
      if (to[i] == i)
        {
          compact[i] = static_cast<VertexId>(kept.size());
          kept.push_back(s.points[i]);
        }
    for (auto &t : s.triangles)
      for (VertexId &x : t)
        x = compact[to[x]];
    s.points.swap(kept);

    std::map<FaceKey, std::size_t> seen;
    std::map<std::pair<VertexId, VertexId>, std::pair<std::size_t, std::size_t>> edges; // count, a triangle
    std::vector<char> used(s.points.size(), 0);
    for (std::size_t k = 0; k < s.triangles.size(); ++k)
      {
        const auto &t = s.triangles[k];
        for (const VertexId x : t)
          used[x] = 1;
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
          {
            error(K::degenerate_triangle, triangle_text(s, k) + " repeats a corner");
            continue;
          }
        if (collinear(s.points[t[0]], s.points[t[1]], s.points[t[2]]))
          error(K::degenerate_triangle, triangle_text(s, k) + " has collinear corners " + to_string(s.points[t[0]]) +
                                          ", " + to_string(s.points[t[1]]) + ", " + to_string(s.points[t[2]]));
        const auto [it, fresh] = seen.emplace(make_face_key(t[0], t[1], t[2]), k);
        if (!fresh)
          error(K::duplicate_triangle, triangle_text(s, k) + " repeats " + triangle_text(s, it->second));
        for (unsigned int i = 0; i < 3; ++i)
          {
            auto &e = edges[std::minmax(t[i], t[(i + 1) % 3])];
            e.second = e.first++ == 0 ? k : e.second;
          }
      }
    for (const auto &[e, c] : edges)
      if (c.first == 1)
        error(K::open_edge, "open boundary: edge " + std::to_string(e.first) + "-" + std::to_string(e.second) +
                              " from " + to_string(s.points[e.first]) + " to " + to_string(s.points[e.second]) +
                              " belongs to " + triangle_text(s, c.second) + " only");
    if (self_intersections)
      {
        const SurfaceValidation crossing = find_crossing_triangles(s, max_reported);
        for (const SurfaceProblem &p : crossing.errors)
          error(p.kind, p.message);
        v.n_errors += crossing.n_errors - crossing.errors.size();
      }
    std::size_t n_found = 0;
    for (const std::string &m : internal::non_manifold_vertices(s, max_reported, n_found))
      error(K::non_manifold_vertex, m);
    v.n_errors += n_found - std::min(n_found, max_reported);
    for (const std::string &m : internal::near_duplicate_vertices(s, near_duplicate_tolerance, max_reported, n_found))
      warning(K::near_duplicate_vertex, m);
    std::string example;
    if (const std::size_t n = internal::inconsistently_oriented_edges(s, example); n > 0)
      warning(K::inconsistent_orientation, "the triangles' orientation is inconsistent across " + std::to_string(n) +
                                             " edge(s), e.g. " + example +
                                             ": ignored, the mesher does not need it (outputs are oriented)");
    for (VertexId i = 0; i < s.points.size(); ++i)
      if (!used[i])
        warning(K::unused_vertex, "vertex " + std::to_string(i) + " at " + to_string(s.points[i]) +
                                    " is on no triangle: it will be meshed as an interior point if inside");
    return v;
  }
} // namespace intact
