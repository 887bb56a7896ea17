#include <intact/base/exceptions.h>
#include <intact/geometry/predicates.h>
#include <intact/io/find_self_intersections.h>
#include <intact/io/validate_surface.h>
#include <intact/recovery/boundary_constraints.h>

#include "io/surface_checks.h"

#include <algorithm>
#include <cmath>
#include <numeric>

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

  namespace
  {
    /// The error and warning lists of a validation, capped at @p max_reported each.
    struct ProblemLists
    {
      SurfaceValidation &v;
      std::size_t max_reported;
      void
      error(const SurfaceProblem::Kind kind, const std::string &m)
      {
        if (v.n_errors++ < max_reported)
          v.errors.push_back({kind, m});
      }
      void
      warning(const SurfaceProblem::Kind kind, const std::string &m)
      {
        if (v.n_warnings++ < max_reported)
          v.warnings.push_back({kind, m});
      }
    };
  } // namespace

  SurfaceValidation
  prepare_surface(SurfaceMesh &s, const std::size_t max_reported)
  {
    SurfaceValidation v;
    ProblemLists lists{v, max_reported};
    auto error = [&lists](SurfaceProblem::Kind kind, const std::string &m) { lists.error(kind, m); };
    auto warning = [&lists](SurfaceProblem::Kind kind, const std::string &m) { lists.warning(kind, m); };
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

    // Exact duplicates: merged into the lowest index.  Sorted runs, not
    // tree maps: these checks run on every input (hammer.obj: 60k triangles).
    std::vector<VertexId> to(s.points.size());
    {
      std::vector<VertexId> order(s.points.size());
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&s](VertexId a, VertexId b) {
        return s.points[a] != s.points[b] ? s.points[a] < s.points[b] : a < b;
      });
      for (std::size_t i = 0; i < order.size(); ++i)
        to[order[i]] = i > 0 && s.points[order[i]] == s.points[order[i - 1]] ? to[order[i - 1]] : order[i];
    }
    for (VertexId i = 0; i < s.points.size(); ++i)
      if (to[i] != i)
        warning(K::duplicate_vertex, "vertex " + std::to_string(i) + " at " + to_string(s.points[i]) +
                                       " repeats vertex " + std::to_string(to[i]) + ": merged");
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
    return v;
  }

  SurfaceValidation
  check_surface(const SurfaceMesh &s, const std::size_t max_reported, const bool self_intersections)
  {
    SurfaceValidation v;
    ProblemLists lists{v, max_reported};
    auto error = [&lists](SurfaceProblem::Kind kind, const std::string &m) { lists.error(kind, m); };
    auto warning = [&lists](SurfaceProblem::Kind kind, const std::string &m) { lists.warning(kind, m); };
    using K = SurfaceProblem::Kind;

    // The first earlier copy of each triangle, and the edges with a triangle each.
    std::vector<std::size_t> repeats(s.triangles.size(), s.triangles.size());
    {
      std::vector<std::pair<FaceKey, std::size_t>> keys;
      keys.reserve(s.triangles.size());
      for (std::size_t k = 0; k < s.triangles.size(); ++k)
        keys.emplace_back(make_face_key(s.triangles[k][0], s.triangles[k][1], s.triangles[k][2]), k);
      std::sort(keys.begin(), keys.end());
      for (std::size_t i = 1; i < keys.size(); ++i)
        if (keys[i].first == keys[i - 1].first)
          repeats[keys[i].second] = repeats[keys[i - 1].second] < s.triangles.size() ? repeats[keys[i - 1].second]
                                                                                     : keys[i - 1].second;
    }
    std::vector<char> used(s.points.size(), 0), repeats_a_corner(s.triangles.size(), 0);
    for (std::size_t k = 0; k < s.triangles.size(); ++k)
      {
        const auto &t = s.triangles[k];
        for (const VertexId x : t)
          used[x] = 1;
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
          {
            error(K::degenerate_triangle, triangle_text(s, k) + " repeats a corner");
            repeats_a_corner[k] = 1;
            continue;
          }
        if (collinear(s.points[t[0]], s.points[t[1]], s.points[t[2]]))
          error(K::degenerate_triangle, triangle_text(s, k) + " has collinear corners " + to_string(s.points[t[0]]) +
                                          ", " + to_string(s.points[t[1]]) + ", " + to_string(s.points[t[2]]));
        if (repeats[k] < s.triangles.size())
          error(K::duplicate_triangle, triangle_text(s, k) + " repeats " + triangle_text(s, repeats[k]));
      }
    // Edges with one triangle, among those that do not repeat a corner.
    const std::vector<TriangleSide> sides = sorted_triangle_sides(s);
    for (std::size_t i = 0; i < sides.size();)
      {
        std::size_t j = i, n = 0, only = 0;
        for (; j < sides.size() && sides[j].low == sides[i].low && sides[j].high == sides[i].high; ++j)
          if (!repeats_a_corner[sides[j].triangle])
            {
              ++n;
              only = j;
            }
        if (n == 1)
          {
            const VertexId a = sides[only].low, b = sides[only].high;
            error(K::open_edge, "open boundary: edge " + std::to_string(a) + "-" + std::to_string(b) + " from " +
                                  to_string(s.points[a]) + " to " + to_string(s.points[b]) + " belongs to " +
                                  triangle_text(s, sides[only].triangle) + " only");
          }
        i = j;
      }
    if (self_intersections)
      {
        const SurfaceValidation crossing = find_crossing_triangles(s, max_reported);
        for (const SurfaceProblem &p : crossing.errors)
          error(p.kind, p.message);
        v.n_errors += crossing.n_errors - crossing.errors.size();
      }
    std::size_t n_found = 0;
    for (const std::string &m : internal::non_manifold_vertices(s, sides, max_reported, n_found))
      error(K::non_manifold_vertex, m);
    v.n_errors += n_found - std::min(n_found, max_reported);
    for (const std::string &m : internal::near_duplicate_vertices(s, near_duplicate_tolerance, max_reported, n_found))
      warning(K::near_duplicate_vertex, m);
    std::string example;
    if (const std::size_t n = internal::inconsistently_oriented_edges(sides, example); n > 0)
      warning(K::inconsistent_orientation, "the triangles' orientation is inconsistent across " + std::to_string(n) +
                                             " edge(s), e.g. " + example +
                                             ": ignored, the mesher does not need it (outputs are oriented)");
    for (VertexId i = 0; i < s.points.size(); ++i)
      if (!used[i])
        warning(K::unused_vertex, "vertex " + std::to_string(i) + " at " + to_string(s.points[i]) +
                                    " is on no triangle: it will be meshed as an interior point if inside");
    return v;
  }

  SurfaceValidation
  validate_surface(SurfaceMesh &s, const std::size_t max_reported, const bool self_intersections)
  {
    SurfaceValidation v = prepare_surface(s, max_reported);
    if (v.valid())
      append_problems(v, check_surface(s, max_reported, self_intersections), max_reported);
    return v;
  }

  void
  append_problems(SurfaceValidation &v, const SurfaceValidation &more, const std::size_t max_reported)
  {
    for (const SurfaceProblem &p : more.errors)
      if (v.errors.size() < max_reported)
        v.errors.push_back(p);
    for (const SurfaceProblem &p : more.warnings)
      if (v.warnings.size() < max_reported)
        v.warnings.push_back(p);
    v.n_errors += more.n_errors;
    v.n_warnings += more.n_warnings;
  }
} // namespace intact
