#include <intact/geometry/predicates.h>
#include <intact/geometry/quality.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/mesh/vertex_star.h>
#include <intact/recovery/boundary_constraints.h>
#include <intact/recovery/recover_patch_by_cavity.h>
#include <intact/recovery/relink_cavity.h>
#include <intact/relocation/relocate_point.h>

#include "base/assert.h"
#include "recovery/cone_quality.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>

namespace intact
{
  namespace
  {
    using internal::cone_quality;
    using Tri = std::array<VertexId, 3>;

    /// Largest cavity (tets) tried; a patch needing more is left to Steiner points.
    constexpr std::size_t max_cavity_tets = 20000;
    /// Times a side may grow towards its best apex.
    constexpr unsigned int max_growth = 40;

    /**
     * The patch, its plane, and which side of the plane each vertex is on
     * (+1 above, -1 below, 0 in it; exact, remembered).
     */
    struct Patch
    {
      TetMesh &mesh;
      std::vector<Tri> triangles;
      std::array<Point3, 3> plane;
      std::unordered_map<VertexId, int> sides;

      int
      side(const VertexId v)
      {
        const auto it = sides.find(v);
        if (it != sides.end())
          return it->second;
        Assert(v != infinite_vertex, dealii::ExcMessage("ghost tets are never in a patch cavity"));
        const int s = orient3d(plane[0], plane[1], plane[2], mesh.point(v));
        sides.emplace(v, s);
        return s;
      }
      const Point3 &
      p(const VertexId v) const
      {
        return mesh.point(v);
      }

      /// Does the segment from @p a (above or below) to @p b (the other side)
      /// meet a patch triangle?  Its crossing point never lies on the outline.
      bool
      crossing_hits(const VertexId a, const VertexId b) const
      {
        for (const Tri &t : triangles)
          {
            const int s0 = orient3d(p(a), p(b), p(t[0]), p(t[1]));
            const int s1 = orient3d(p(a), p(b), p(t[1]), p(t[2]));
            const int s2 = orient3d(p(a), p(b), p(t[2]), p(t[0]));
            if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0))
              return true;
          }
        return false;
      }

      /// Do the interiors of two triangles of the plane overlap?  Separating
      /// edges, with 2D orientations read as orient3d against @p off, a
      /// point off the plane.
      bool
      interiors_overlap(const Tri &g, const Tri &f, const VertexId off) const
      {
        const Tri *pair[2] = {&g, &f};
        for (int k = 0; k < 2; ++k)
          {
            const Tri &s = *pair[k], &o = *pair[1 - k];
            for (int i = 0; i < 3; ++i)
              {
                const Point3 &x = p(s[i]), &y = p(s[(i + 1) % 3]);
                const int inside = orient3d(x, y, p(s[(i + 2) % 3]), p(off));
                bool separated = true;
                for (const VertexId q : o)
                  separated = separated && orient3d(x, y, p(q), p(off)) * inside <= 0;
                if (separated)
                  return false;
              }
          }
        return true;
      }

      /// Does the real tet @p t meet the interior of the patch with positive area?
      bool
      overlaps(const TetId t)
      {
        const VertexId *v = mesh.vertices(t);
        int s[4], n_zero = 0, n_pos = 0, n_neg = 0;
        for (int i = 0; i < 4; ++i)
          {
            s[i] = side(v[i]);
            n_zero += s[i] == 0, n_pos += s[i] > 0, n_neg += s[i] < 0;
          }
        if (n_pos > 0 && n_neg > 0)
          {
            for (int i = 0; i < 4; ++i)
              for (int j = 0; j < 4; ++j)
                if (s[i] > 0 && s[j] < 0 && crossing_hits(v[i], v[j]))
                  return true;
            return false;
          }
        if (n_zero != 3)
          return false;
        Tri g{};
        VertexId off = invalid_vertex;
        for (int i = 0, k = 0; i < 4; ++i)
          if (s[i] == 0)
            g[k++] = v[i];
          else
            off = v[i];
        for (const Tri &f : triangles)
          if (interiors_overlap(g, f, off))
            return true;
        return false;
      }
    };

    /// The real tets whose interiors meet the patch: seeds in the stars of
    /// its vertices, then a flood across faces.  Empty if it grows too large.
    std::vector<TetId>
    crossing_tets(Patch &patch, std::vector<TetId> &scratch)
    {
      TetMesh &mesh = patch.mesh;
      std::vector<TetId> cavity, seen;
      std::vector<VertexId> corners;
      for (const Tri &t : patch.triangles)
        corners.insert(corners.end(), t.begin(), t.end());
      std::sort(corners.begin(), corners.end());
      corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
      auto visit = [&](const TetId t) {
        if (mesh.flags(t) & TetMesh::mark_b)
          return;
        mesh.set_flags(t, mesh.flags(t) | TetMesh::mark_b);
        seen.push_back(t);
        if (!mesh.is_ghost(t) && patch.overlaps(t))
          cavity.push_back(t);
      };
      for (const VertexId c : corners)
        {
          scratch.clear(); // collect_vertex_star() appends, and marks with mark_a
          collect_vertex_star(mesh, c, scratch);
          for (const TetId t : scratch)
            visit(t);
        }
      for (std::size_t i = 0; i < cavity.size() && cavity.size() <= max_cavity_tets; ++i)
        for (unsigned int f = 0; f < 4; ++f)
          visit(tet_of(mesh.neighbor(cavity[i], f)));
      for (const TetId t : seen)
        mesh.set_flags(t, mesh.flags(t) & ~TetMesh::mark_b);
      if (cavity.size() > max_cavity_tets)
        cavity.clear();
      std::sort(cavity.begin(), cavity.end());
      return cavity;
    }

    /// One side of the plane: the faces of the cavity on that side, then
    /// the patch triangles, each oriented with the inside positive.
    struct Side
    {
      int sign = 1;
      std::vector<Tri> faces;
      /// The cavity faces among `faces`, as seen from inside.
      std::vector<FaceRef> refs;
    };

    /// Splits the boundary of @p cavity (sorted) into the two sides; false if
    /// a boundary face crosses the plane or a constrained face would be
    /// removed.  A boundary face in the plane belongs to its tet's side.
    bool
    split_sides(Patch &patch, const std::vector<TetId> &cavity, Side &up, Side &down)
    {
      TetMesh &mesh = patch.mesh;
      up = Side{+1, {}, {}}, down = Side{-1, {}, {}};
      for (const TetId t : cavity)
        for (unsigned int f = 0; f < 4; ++f)
          {
            const FaceRef r = make_face(t, f);
            if (std::binary_search(cavity.begin(), cavity.end(), tet_of(mesh.opposite(r))))
              {
                if (is_face_constrained(mesh, r))
                  return false;
                continue;
              }
            const auto &fv = tet_numbering::face_vertex[f];
            const Tri tri{mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2])};
            int lo = 1, hi = -1;
            for (const VertexId v : tri)
              lo = std::min(lo, patch.side(v)), hi = std::max(hi, patch.side(v));
            if (lo < 0 && hi > 0)
              return false;
            const int sign = hi > 0 ? 1 : lo < 0 ? -1 : patch.side(mesh.vertex(t, f));
            Side &s = sign > 0 ? up : down;
            s.faces.push_back(tri);
            s.refs.push_back(r);
          }
      return true;
    }

    /// Adds the patch triangles to a side's faces, oriented towards it.
    bool
    add_patch_faces(Patch &patch, Side &s)
    {
      VertexId ref = invalid_vertex;
      for (const Tri &f : s.faces)
        for (const VertexId v : f)
          if (patch.side(v) == s.sign)
            ref = v;
      if (ref == invalid_vertex)
        return false;
      for (const Tri &t : patch.triangles)
        {
          Tri o = t;
          if (orient3d(patch.p(o[0]), patch.p(o[1]), patch.p(o[2]), patch.p(ref)) < 0)
            std::swap(o[1], o[2]);
          s.faces.push_back(o);
        }
      return true;
    }

    /// Every vertex and every constrained edge of the cavity is on a face of
    /// one of its sides: nothing is lost when the cavity is re-made.
    bool
    nothing_lost(const TetMesh &mesh, const std::vector<TetId> &cavity, const Side &up, const Side &down,
                 const std::vector<VertexId> &disposable, std::vector<VertexId> &swallowed)
    {
      swallowed.clear();
      std::vector<VertexId> kept_vertices;
      std::vector<std::uint64_t> kept_edges;
      for (const Side *s : {&up, &down})
        for (const Tri &f : s->faces)
          for (int i = 0; i < 3; ++i)
            {
              kept_vertices.push_back(f[i]);
              kept_edges.push_back(make_edge_key(f[i], f[(i + 1) % 3]));
            }
      std::sort(kept_vertices.begin(), kept_vertices.end());
      std::sort(kept_edges.begin(), kept_edges.end());
      for (const TetId t : cavity)
        {
          for (unsigned int i = 0; i < 4; ++i)
            if (!std::binary_search(kept_vertices.begin(), kept_vertices.end(), mesh.vertex(t, i)))
              {
                if (!std::binary_search(disposable.begin(), disposable.end(), mesh.vertex(t, i)))
                  return false;
                swallowed.push_back(mesh.vertex(t, i));
              }
          for (unsigned int e = 0; e < 6; ++e)
            if (is_edge_constrained(mesh, t, e) &&
                !std::binary_search(kept_edges.begin(), kept_edges.end(),
                                    make_edge_key(mesh.vertex(t, tet_numbering::edge_vertex[e][0]),
                                             mesh.vertex(t, tet_numbering::edge_vertex[e][1]))))
              return false;
        }
      return true;
    }

    /**
     * Another point to grow towards: above the area centroid of the
     * patch, at a quarter of the patch's size.  It leads where the centre
     * of blocking_faces() does not (a cap of an elliptic cylinder whose
     * other cap is recovered: that centre is deep inside).
     */
    /// (b - a) x (c - a): orient3d(a, b, c, x) > 0 on the side it points to.
    std::array<double, 3>
    normal(const Point3 &a, const Point3 &b, const Point3 &c)
    {
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    }

    double
    length(const std::array<double, 3> &n)
    {
      return std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    }

    Point3
    target_point(Patch &patch, const Side &s)
    {
      Point3 c{0, 0, 0};
      double total = 0;
      for (const Tri &t : patch.triangles)
        {
          const Point3 &a = patch.p(t[0]), &b = patch.p(t[1]), &d = patch.p(t[2]);
          const double area = 0.5 * length(normal(a, b, d));
          for (int k = 0; k < 3; ++k)
            c[k] += area * (a[k] + b[k] + d[k]) / 3;
          total += area;
        }
      const auto n = normal(patch.plane[0], patch.plane[1], patch.plane[2]);
      const double h = s.sign * 0.25 * std::sqrt(total) / length(n);
      for (int k = 0; k < 3; ++k)
        c[k] = c[k] / total + h * n[k];
      return c;
    }

    /// Can the side grow across its face @p i: is it a face of the cavity,
    /// unconstrained, with a real tet behind it that stays on the side?
    bool
    can_grow_across(Patch &patch, const Side &s, const std::size_t i)
    {
      if (i >= s.refs.size())
        return false; // a patch triangle
      TetMesh &mesh = patch.mesh;
      const FaceRef r = s.refs[i];
      const TetId u = tet_of(mesh.opposite(r));
      if (is_face_constrained(mesh, r) || mesh.is_ghost(u))
        return false;
      for (unsigned int k = 0; k < 4; ++k)
        if (patch.side(mesh.vertex(u, k)) * s.sign < 0)
          return false;
      return true;
    }

    /**
     * The faces to grow across when no apex sees the side: those that the
     * centre of the region seen by every face the side cannot grow across
     * (patch triangles, constrained faces, faces with the other side
     * behind) sees from outside.  A notch above an inner edge of the patch
     * (two faces rising from it, each seen from inside only from beyond
     * the other) blocks every apex, and growing across such faces fills
     * it.  If that region is empty or flat, growing is hopeless, and the
     * answer is empty.
     */
    std::vector<std::size_t>
    blocking_faces(Patch &patch, const Side &s, FeasibleRegionSolver &solver)
    {
      TetMesh &mesh = patch.mesh;
      StarBoundary hard;
      std::vector<std::size_t> soft;
      for (std::size_t i = 0; i < s.faces.size(); ++i)
        if (can_grow_across(patch, s, i))
          soft.push_back(i);
        else
          hard.faces.push_back({mesh.point(s.faces[i][0]), mesh.point(s.faces[i][1]), mesh.point(s.faces[i][2])});
      const FeasibleRegion region = solver.solve(hard, false);
      if (region.status != FeasibleRegion::Status::interior)
        return {};
      std::vector<std::size_t> blocking;
      for (const std::size_t i : soft)
        {
          const Tri &f = s.faces[i];
          if (orient3d(mesh.point(f[0]), mesh.point(f[1]), mesh.point(f[2]), region.chebyshev_centre) <= 0)
            blocking.push_back(i);
        }
      return blocking;
    }

    /// Where a side is coned from: a vertex of its own, or a new point.
    struct Apex
    {
      VertexId vertex = invalid_vertex;
      Point3 point{0, 0, 0};
      double gamma = -1;
      bool is_new = false;
      /**
       * Without an apex, the faces (indices into the side's faces) to grow
       * across, in the order they are tried: those target_point() sees
       * from outside, those blocking_faces() names, and those that the
       * vertex with the fewest such faces sees from outside.
       */
      std::array<std::vector<std::size_t>, 3> blocking;
    };

    /// The best apex of a side whose cone has gamma >= @p min_gamma: its own
    /// vertices strictly on its side first, else the Chebyshev centre of its kernel.
    Apex
    find_apex(Patch &patch, const Side &s, FeasibleRegionSolver &solver, const double min_gamma)
    {
      TetMesh &mesh = patch.mesh;
      Apex best;
      std::vector<VertexId> candidates;
      for (const Tri &f : s.faces)
        for (const VertexId v : f)
          if (patch.side(v) == s.sign)
            candidates.push_back(v);
      std::sort(candidates.begin(), candidates.end());
      candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
      std::vector<std::size_t> fewest(s.faces.size() + 1);
      for (const VertexId v : candidates)
        {
          std::vector<std::size_t> violated;
          const double g = cone_quality(mesh, s.faces, mesh.point(v), v, &violated);
          if (g >= min_gamma && g > best.gamma)
            best = Apex{v, mesh.point(v), g, false, {}};
          if (!violated.empty() && violated.size() < fewest.size())
            fewest = std::move(violated);
        }
      if (best.gamma >= 0)
        return best;
      StarBoundary star;
      Point3 centroid{0, 0, 0};
      for (const Tri &f : s.faces)
        {
          star.faces.push_back({mesh.point(f[0]), mesh.point(f[1]), mesh.point(f[2])});
          for (int k = 0; k < 3; ++k)
            centroid[k] += mesh.point(f[0])[k] / double(s.faces.size());
        }
      const Relocation r = relocate_point(star, centroid, solver, {false, RegionPoint::chebyshev_centre});
      if (r.status == Relocation::Status::moved)
        {
          const double g = cone_quality(mesh, s.faces, r.position, invalid_vertex);
          if (g >= min_gamma)
            return Apex{invalid_vertex, r.position, g, true, {}};
        }
      // No apex: where to grow.
      cone_quality(mesh, s.faces, target_point(patch, s), invalid_vertex, &best.blocking[0]);
      best.blocking[1] = blocking_faces(patch, s, solver);
      if (fewest.size() <= s.faces.size())
        best.blocking[2] = std::move(fewest);
      return best;
    }

    /// New tets for one side; new points take the ids first_new, first_new + 1, ...
    struct Fill
    {
      bool ok = false;
      std::vector<std::array<VertexId, 4>> tets;
      std::vector<Point3> points;
      /// If not ok: Apex::blocking.
      std::array<std::vector<std::size_t>, 3> blocking;
    };

    /// Fills a side with the cone from its best apex.
    Fill
    cone_fill(Patch &patch, const Side &s, FeasibleRegionSolver &solver, const VertexId first_new,
              const double min_gamma)
    {
      Apex apex = find_apex(patch, s, solver, min_gamma);
      Fill fill;
      if (apex.gamma < 0)
        {
          fill.blocking = std::move(apex.blocking);
          return fill;
        }
      fill.ok = true;
      const VertexId a = apex.is_new ? first_new : apex.vertex;
      if (apex.is_new)
        fill.points.push_back(apex.point);
      for (const Tri &f : s.faces)
        if (f[0] != a && f[1] != a && f[2] != a)
          fill.tets.push_back({f[0], f[1], f[2], a});
      return fill;
    }

    /**
     * Adds to @p cavity (sorted) the tets behind the faces of side @p s that
     * block its best apex, so that their other faces replace them: the
     * side grows towards a shape its apex sees whole.  Faces it cannot
     * grow across (can_grow_across()), and tets that would wrap a
     * constrained face, are skipped.  False if nothing could be added.
     */
    bool
    grow_towards_apex(Patch &patch, const Side &s, const std::vector<std::size_t> &blocking,
                      std::vector<TetId> &cavity)
    {
      TetMesh &mesh = patch.mesh;
      std::vector<TetId> added;
      for (const std::size_t i : blocking)
        {
          if (!can_grow_across(patch, s, i))
            continue;
          const TetId u = tet_of(mesh.opposite(s.refs[i]));
          bool wraps = false;
          for (unsigned int g = 0; g < 4; ++g)
            if (is_face_constrained(mesh, make_face(u, g)))
              {
                const TetId w = tet_of(mesh.neighbor(u, g));
                wraps = wraps || std::binary_search(cavity.begin(), cavity.end(), w) ||
                        std::find(added.begin(), added.end(), w) != added.end();
              }
          if (!wraps)
            added.push_back(u);
        }
      std::sort(added.begin(), added.end());
      added.erase(std::unique(added.begin(), added.end()), added.end());
      if (added.empty() || cavity.size() + added.size() > max_cavity_tets)
        return false;
      cavity.insert(cavity.end(), added.begin(), added.end());
      std::sort(cavity.begin(), cavity.end());
      return true;
    }

    /// Marks the patch triangles and their edges constrained.
    void
    mark_patch(TetMesh &mesh, const std::vector<Tri> &triangles, std::vector<TetId> &scratch)
    {
      for (const Tri &t : triangles)
        {
          const FaceRef r = find_face(mesh, t[0], t[1], t[2], scratch);
          Assert(r != invalid_face, dealii::ExcMessage("a re-made patch triangle is not a face"));
          set_face_constrained(mesh, r);
          for (int i = 0; i < 3; ++i)
            mark_edge_constrained(mesh, t[i], t[(i + 1) % 3], scratch);
        }
    }

    /// A cavity split into its two sides, checked to lose nothing.
    struct Shape
    {
      std::vector<TetId> cavity;
      Side up, down;
      std::vector<VertexId> swallowed;
    };

    /// Splits @p cavity into a Shape; an empty string, or why it cannot be re-made.
    std::string
    shape_cavity(Patch &patch, const PatchInput &input, std::vector<TetId> cavity, Shape &shape)
    {
      shape.cavity = std::move(cavity);
      if (!split_sides(patch, shape.cavity, shape.up, shape.down))
        return "a constrained face would be removed";
      if (!add_patch_faces(patch, shape.up) || !add_patch_faces(patch, shape.down))
        return "the cavity is on one side of the plane";
      if (!nothing_lost(patch.mesh, shape.cavity, shape.up, shape.down, input.disposable, shape.swallowed))
        return "the cavity would lose a constrained edge or a vertex";
      return {};
    }

    /// Grows @p shape across the faces that block its sides' apexes, in the
    /// order of Apex::blocking.  False, and @p shape unchanged, if no growth
    /// gives a cavity that loses nothing.
    bool
    grow_shape(Patch &patch, const PatchInput &input, Shape &shape, const Fill &up, const Fill &down)
    {
      for (int towards = 0; towards < 3; ++towards)
        {
          std::vector<TetId> more = shape.cavity;
          if ((!up.ok && !grow_towards_apex(patch, shape.up, up.blocking[towards], more)) ||
              (!down.ok && !grow_towards_apex(patch, shape.down, down.blocking[towards], more)))
            continue;
          Shape grown;
          if (shape_cavity(patch, input, std::move(more), grown).empty())
            {
              shape = std::move(grown);
              return true;
            }
        }
      return false;
    }

    /// Both sides filled by cones, growing while that helps.  False if
    /// growth runs out first.
    bool
    fill_both(Patch &patch, const PatchInput &input, Shape &shape, FeasibleRegionSolver &solver,
              const double min_gamma, Fill &up, Fill &down)
    {
      const VertexId first_new = static_cast<VertexId>(patch.mesh.n_vertices());
      for (unsigned int growth = 0;; ++growth)
        {
          up = cone_fill(patch, shape.up, solver, first_new, min_gamma);
          down = cone_fill(patch, shape.down, solver, first_new + static_cast<VertexId>(up.points.size()), min_gamma);
          if (up.ok && down.ok)
            return true;
          if (growth == max_growth || !grow_shape(patch, input, shape, up, down))
            return false;
        }
    }

    /// The first outline edge of @p patch that is not a mesh edge, as text; empty if none.
    std::string
    missing_outline_edge(TetMesh &mesh, const std::vector<Tri> &triangles, std::vector<TetId> &scratch)
    {
      std::map<std::uint64_t, int> uses;
      for (const Tri &t : triangles)
        for (int i = 0; i < 3; ++i)
          ++uses[make_edge_key(t[i], t[(i + 1) % 3])];
      for (const auto &[e, n] : uses)
        {
          const VertexId a = static_cast<VertexId>(e >> 32), b = static_cast<VertexId>(e & 0xFFFFFFFFu);
          if (n == 1 && find_edge_tet(mesh, a, b, scratch) == invalid_tet)
            return std::to_string(a) + "-" + std::to_string(b);
        }
      return {};
    }
  } // namespace

  PatchRecovery
  recover_patch_by_cavity(TetMesh &mesh, const PatchInput &input, FeasibleRegionSolver &solver,
                          const double min_gamma)
  {
    PatchRecovery result;
    Patch patch{mesh, input.triangles, input.plane, {}};
    if (patch.triangles.empty())
      return result.reason = "empty patch", result;
    for (const VertexId v : input.in_plane)
      patch.sides[v] = 0;
    std::vector<TetId> scratch;
    // The outline must be made of mesh edges: then no tet crosses it.
    const std::string missing = missing_outline_edge(mesh, patch.triangles, scratch);
    if (!missing.empty())
      return result.reason = "outline edge " + missing + " is missing", result;
    std::vector<TetId> crossing = crossing_tets(patch, scratch);
    if (crossing.empty())
      return result.reason = "no crossing tets, or too many", result;
    Shape shape;
    result.reason = shape_cavity(patch, input, std::move(crossing), shape);
    if (!result.reason.empty())
      return result;
    Fill up, down;
    if (!fill_both(patch, input, shape, solver, min_gamma, up, down))
      return result.reason = "no apex sees a side of the cavity, however it grows", result;
    // Check that the two fills make one mesh of the cavity, then commit.
    std::vector<std::array<VertexId, 4>> fresh = up.tets;
    fresh.insert(fresh.end(), down.tets.begin(), down.tets.end());
    std::vector<FaceRef> outside;
    std::vector<std::array<VertexId, 3>> faces;
    std::vector<std::array<VertexId, 2>> edges;
    record_cavity(mesh, shape.cavity, outside, faces, edges);
    if (!cavity_pairs_up(mesh, fresh, outside))
      return result.reason = "the fills do not mesh the cavity", result;
    for (const Fill *f : {&up, &down})
      for (const Point3 &q : f->points)
        mesh.add_vertex(q);
    replace_cavity(mesh, shape.cavity, fresh, outside, faces, edges);
    std::sort(shape.swallowed.begin(), shape.swallowed.end());
    shape.swallowed.erase(std::unique(shape.swallowed.begin(), shape.swallowed.end()), shape.swallowed.end());
    for (const VertexId x : shape.swallowed)
      mesh.set_vertex_tet(x, invalid_tet);
    mark_patch(mesh, patch.triangles, scratch);
    result.status = PatchRecovery::Status::recovered;
    result.removed = std::move(shape.swallowed);
    result.new_points = up.points.size() + down.points.size();
    result.cavity_tets = shape.cavity.size();
    return result;
  }
} // namespace intact
