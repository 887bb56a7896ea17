#include <intact/base/exceptions.h>
#include <intact/geometry/bounding_box.h>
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
      {
        const Point3 at = contact_point(s, p);
        v.errors.push_back({SurfaceProblem::Kind::self_intersection,
                            "self-intersection: " + triangle_text(s, p.first) + " and " + triangle_text(s, p.second) +
                              " cross each other near " + to_string(at),
                            {p.first, p.second},
                            {},
                            {at}});
      }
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
      error(SurfaceProblem p)
      {
        if (v.n_errors++ < max_reported)
          v.errors.push_back(std::move(p));
      }
      void
      warning(SurfaceProblem p)
      {
        if (v.n_warnings++ < max_reported)
          v.warnings.push_back(std::move(p));
      }
    };
  } // namespace

  namespace
  {
    /**
     * Coordinates outside [-max_coordinate, max_coordinate], or a model
     * smaller than min_model_size, are errors: the predicates stay exact
     * there, but the constructions (the Delaunay's bounding points,
     * circumcentres, volumes, quality measures) overflow or underflow.
     */
    void
    check_coordinate_range(const SurfaceMesh &s, ProblemLists &lists)
    {
      if (s.points.empty())
        return;
      const auto [lo, hi] = bounding_box(s.points);
      std::size_t far = s.points.size();
      for (std::size_t i = 0; i < s.points.size() && far == s.points.size(); ++i)
        for (int d = 0; d < 3; ++d)
          if (std::abs(s.points[i][d]) > max_coordinate)
            far = i;
      const double size = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
      const std::string range = "intact takes coordinates within +-1e50 and models at least 1e-50 across: the "
                                "predicates stay exact beyond, but the constructions (Delaunay bounding points, "
                                "circumcentres, volumes, quality) overflow or underflow; scale the model into range";
      if (far < s.points.size())
        lists.error({SurfaceProblem::Kind::coordinate_range,
                     "vertex " + std::to_string(far) + " at " + to_string(s.points[far]) +
                       " is outside the supported coordinate range: " + range,
                     {},
                     {VertexId(far)},
                     {s.points[far]}});
      else if (size < min_model_size && size > 0)
        lists.error({SurfaceProblem::Kind::coordinate_range,
                     "the model is " + std::to_string(size) + " across, below the supported size: " + range,
                     {},
                     {},
                     {lo, hi}});
    }
  } // namespace

  SurfaceValidation
  prepare_surface(SurfaceMesh &s, const std::size_t max_reported)
  {
    SurfaceValidation v;
    ProblemLists lists{v, max_reported};
    auto error = [&lists](SurfaceProblem p) { lists.error(std::move(p)); };
    auto warning = [&lists](SurfaceProblem p) { lists.warning(std::move(p)); };
    using K = SurfaceProblem::Kind;
    for (std::size_t i = 0; i < s.points.size(); ++i)
      if (!std::isfinite(s.points[i][0]) || !std::isfinite(s.points[i][1]) || !std::isfinite(s.points[i][2]))
        error({K::non_finite_vertex, "vertex " + std::to_string(i) + " has a non-finite coordinate " +
                                       to_string(s.points[i]), {}, {VertexId(i)}, {s.points[i]}});
    for (std::size_t k = 0; k < s.triangles.size(); ++k)
      for (const VertexId x : s.triangles[k])
        if (x >= s.points.size())
          error({K::index_out_of_range,
                 triangle_text(s, k) + " names vertex " + std::to_string(x) + " of " + std::to_string(s.points.size()),
                 {k},
                 {x}});
    if (!v.valid())
      return v; // nothing below can be evaluated
    check_coordinate_range(s, lists);
    if (!v.valid())
      return v;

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
        warning({K::duplicate_vertex,
                 "vertex " + std::to_string(i) + " at " + to_string(s.points[i]) + " repeats vertex " +
                   std::to_string(to[i]) + ": merged",
                 {},
                 {i, to[i]},
                 {s.points[i]}});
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
    auto error = [&lists](SurfaceProblem p) { lists.error(std::move(p)); };
    auto warning = [&lists](SurfaceProblem p) { lists.warning(std::move(p)); };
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
            error({K::degenerate_triangle, triangle_text(s, k) + " repeats a corner", {k}, {t[0], t[1], t[2]}});
            repeats_a_corner[k] = 1;
            continue;
          }
        if (collinear(s.points[t[0]], s.points[t[1]], s.points[t[2]]))
          error({K::degenerate_triangle,
                 triangle_text(s, k) + " has collinear corners " + to_string(s.points[t[0]]) + ", " +
                   to_string(s.points[t[1]]) + ", " + to_string(s.points[t[2]]),
                 {k},
                 {t[0], t[1], t[2]},
                 {s.points[t[0]], s.points[t[1]], s.points[t[2]]}});
        if (repeats[k] < s.triangles.size())
          error({K::duplicate_triangle, triangle_text(s, k) + " repeats " + triangle_text(s, repeats[k]),
                 {k, repeats[k]}, {t[0], t[1], t[2]}});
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
            error({K::open_edge,
                   "open boundary: edge " + std::to_string(a) + "-" + std::to_string(b) + " from " +
                     to_string(s.points[a]) + " to " + to_string(s.points[b]) + " belongs to " +
                     triangle_text(s, sides[only].triangle) + " only",
                   {sides[only].triangle},
                   {a, b},
                   {s.points[a], s.points[b]}});
          }
        i = j;
      }
    if (self_intersections)
      {
        const SurfaceValidation crossing = find_crossing_triangles(s, max_reported);
        for (const SurfaceProblem &p : crossing.errors)
          error(p);
        v.n_errors += crossing.n_errors - crossing.errors.size();
      }
    std::size_t n_found = 0;
    for (SurfaceProblem &p : internal::non_manifold_vertices(s, sides, max_reported, n_found))
      error(std::move(p));
    v.n_errors += n_found - std::min(n_found, max_reported);
    for (SurfaceProblem &p : internal::near_duplicate_vertices(s, near_duplicate_tolerance, max_reported, n_found))
      warning(std::move(p));
    std::string example;
    if (const std::size_t n = internal::inconsistently_oriented_edges(sides, example); n > 0)
      warning({K::inconsistent_orientation, "the triangles' orientation is inconsistent across " + std::to_string(n) +
                                              " edge(s), e.g. " + example +
                                              ": ignored, the mesher does not need it (outputs are oriented)"});
    for (VertexId i = 0; i < s.points.size(); ++i)
      if (!used[i])
        warning({K::unused_vertex,
                 "vertex " + std::to_string(i) + " at " + to_string(s.points[i]) +
                   " is on no triangle: it will be meshed as an interior point if inside",
                 {},
                 {i},
                 {s.points[i]}});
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
