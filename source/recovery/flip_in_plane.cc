#include <intact/geometry/predicates.h>
#include <intact/geometry/quality.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/edge_ring.h>
#include <intact/mesh/find_simplex.h>
#include <intact/recovery/flip_in_plane.h>
#include <intact/recovery/relink_cavity.h>
#include <intact/relocation/relocate_point.h>

#include "recovery/cone_quality.h"

#include <algorithm>
#include <array>
#include <compare>
#include <string>
#include <vector>

namespace intact
{
  namespace
  {
    using Tri = std::array<VertexId, 3>;
    using Tet = std::array<VertexId, 4>;

    /// Times a half may grow across the faces that hide its apex.
    constexpr unsigned int max_growth = 8;
    /// Below this gamma, a new apex near the middle of the edge is poor.
    constexpr double poor_gamma = 1e-3;

    /// One side's half of the star of c-d, possibly grown.
    struct Half
    {
      /// Its faces, oriented inwards, and the tet face each is (invalid_face
      /// for the two flipped in-plane triangles, which are new).
      std::vector<Tri> faces;
      std::vector<FaceRef> refs;
      std::vector<TetId> tets;
      /// Its vertices strictly off the plane: apex candidates.
      std::vector<VertexId> off_plane;
      /// Where a new apex is looked for: from the middle of c-d towards this.
      Point3 towards{0, 0, 0};
    };

    /// One more face of @p half.
    void
    add_face(Half &half, const Tri &v, const FaceRef ref)
    {
      half.faces.push_back(v);
      half.refs.push_back(ref);
    }

    double
    cone_quality(const TetMesh &mesh, const Half &half, const Point3 &apex, const VertexId apex_id,
                 std::vector<std::size_t> *violated = nullptr, const double min_gamma = 0)
    {
      return internal::cone_quality(mesh, half.faces, apex, apex_id, violated, min_gamma);
    }

    /// The half between ring positions @p from and @p to (exclusive), going forwards.
    bool
    collect_half(const TetMesh &mesh, const EdgeRing &er, const std::size_t from, const std::size_t to,
                 const Tri &flip_c, const Tri &flip_d, Half &half)
    {
      const std::size_t n = er.ring.size();
      for (std::size_t i = (from + 1) % n;; i = (i + 1) % n)
        {
          const TetId t = er.tets[i]; // between ring[i - 1] and ring[i]
          half.tets.push_back(t);
          for (const VertexId apex : {er.u, er.v})
            {
              const unsigned int j = mesh.local_index(t, apex);
              const auto &fv = tet_numbering::face_vertex[j];
              add_face(half, {mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2])}, make_face(t, j));
            }
          if (i == to)
            break;
          half.off_plane.push_back(er.ring[i]);
          for (unsigned int k = 0; k < 3; ++k)
            half.towards[k] += mesh.point(er.ring[i])[k];
        }
      if (half.off_plane.empty())
        return false;
      for (unsigned int k = 0; k < 3; ++k)
        half.towards[k] /= double(half.off_plane.size());
      // The flipped triangles, turned to face this side.
      const Point3 &w = mesh.point(half.off_plane.front());
      for (Tri f : {flip_c, flip_d})
        {
          const int o = orient3d(mesh.point(f[0]), mesh.point(f[1]), mesh.point(f[2]), w);
          if (o == 0)
            return false;
          if (o < 0)
            std::swap(f[0], f[1]);
          add_face(half, f, invalid_face);
        }
      return true;
    }

    /**
     * A new apex for @p half: the centre of the largest ball in its kernel
     * (one LP), else the first point that works on the way from the middle
     * of c-d towards the half's ring, halving the step: the kernel of the
     * star holds points near the middle of c-d, but a sliver in it can make
     * the kernel too thin for the LP.  If none works, @p violated lists the
     * faces that hide the last point tried.
     */
    bool
    new_apex(const TetMesh &mesh, const Half &half, const Point3 &middle, FeasibleRegionSolver &solver,
             const double min_gamma, const double path_gamma, Point3 &apex, std::vector<std::size_t> &violated)
    {
      StarBoundary star;
      Point3 start{0, 0, 0};
      for (const Tri &f : half.faces)
        {
          star.faces.push_back({mesh.point(f[0]), mesh.point(f[1]), mesh.point(f[2])});
          for (unsigned int k = 0; k < 3; ++k)
            for (unsigned int i = 0; i < 3; ++i)
              start[i] += mesh.point(f[k])[i] / (3.0 * double(half.faces.size()));
        }
      const Relocation r = relocate_point(star, start, solver, {false, RegionPoint::chebyshev_centre});
      if (r.status == Relocation::Status::moved && cone_quality(mesh, half, r.position, invalid_vertex) >= min_gamma)
        {
          apex = r.position;
          return true;
        }
      for (double t = 0.5; t > 1e-12; t *= 0.5)
        {
          for (unsigned int i = 0; i < 3; ++i)
            apex[i] = middle[i] + t * (half.towards[i] - middle[i]);
          if (cone_quality(mesh, half, apex, invalid_vertex) >= path_gamma)
            return true;
        }
      violated.clear();
      cone_quality(mesh, half, apex, invalid_vertex, &violated, path_gamma);
      return false;
    }

    /// Is @p v a vertex of a face of @p half?
    bool
    on_half(const Half &half, const VertexId v)
    {
      for (const Tri &f : half.faces)
        if (f[0] == v || f[1] == v || f[2] == v)
          return true;
      return false;
    }

    /// The index of the face of @p half that is tet face @p r; npos if none.
    std::size_t
    find_face(const Half &half, const FaceRef r)
    {
      for (std::size_t i = 0; i < half.refs.size(); ++i)
        if (half.refs[i] == r)
          return i;
      return std::string::npos;
    }

    /**
     * Grows @p half by the tet behind each face of @p violated that may be
     * crossed: a real tet of neither half, behind an unconstrained face.
     * Every face it shares with the half goes, its other faces come in.  A
     * tet that shares one face only must bring a new vertex, so the half
     * stays a ball.  False if no tet could be added.
     */
    bool
    grow(const TetMesh &mesh, Half &half, const Half &other, const std::vector<std::size_t> &violated)
    {
      std::vector<FaceRef> refs;
      for (const std::size_t i : violated)
        if (half.refs[i] != invalid_face && !is_face_constrained(mesh, half.refs[i]))
          refs.push_back(half.refs[i]);
      bool grown = false;
      for (const FaceRef r : refs)
        {
          if (find_face(half, r) == std::string::npos)
            continue; // an earlier tet took it
          const FaceRef back = mesh.opposite(r);
          const TetId x = tet_of(back);
          if (mesh.is_ghost(x) || std::count(other.tets.begin(), other.tets.end(), x))
            continue;
          std::size_t shared[4];
          unsigned int n_shared = 0;
          bool allowed = true;
          for (unsigned int j = 0; j < 4 && allowed; ++j)
            {
              const FaceRef fx = make_face(x, j);
              shared[j] = find_face(half, mesh.opposite(fx));
              n_shared += shared[j] != std::string::npos;
              allowed = shared[j] != std::string::npos || !is_face_constrained(mesh, fx);
            }
          // Three shared faces would leave their common vertex inside.
          const VertexId w = mesh.vertex(x, face_of(back));
          if (!allowed || n_shared > 2 || (n_shared == 1 && on_half(half, w)))
            continue;
          std::vector<std::size_t> gone;
          for (unsigned int j = 0; j < 4; ++j)
            if (shared[j] != std::string::npos)
              gone.push_back(shared[j]);
          std::sort(gone.rbegin(), gone.rend());
          for (const std::size_t i : gone)
            {
              half.faces.erase(half.faces.begin() + static_cast<std::ptrdiff_t>(i));
              half.refs.erase(half.refs.begin() + static_cast<std::ptrdiff_t>(i));
            }
          for (unsigned int j = 0; j < 4; ++j)
            if (shared[j] == std::string::npos)
              {
                const auto &fv = tet_numbering::face_vertex[j];
                add_face(half, {mesh.vertex(x, fv[0]), mesh.vertex(x, fv[1]), mesh.vertex(x, fv[2])},
                         make_face(x, j));
              }
          half.tets.push_back(x);
          if (std::find(half.off_plane.begin(), half.off_plane.end(), w) == half.off_plane.end())
            half.off_plane.push_back(w);
          grown = true;
        }
      return grown;
    }

    /// The half made again as the cone from its best vertex off the plane,
    /// else from a new point (appended to @p points, id @p next_id) if @p solver is
    /// given, growing the half where that point is hidden.
    bool
    cone_half(const TetMesh &mesh, Half &half, const Half &other, const Point3 &middle, FeasibleRegionSolver *solver,
              const double min_gamma, const VertexId next_id, std::vector<Point3> &points, std::vector<Tet> &fresh)
    {
      VertexId apex = invalid_vertex;
      for (unsigned int growth = 0; apex == invalid_vertex; ++growth)
        {
          double best = -1;
          for (const VertexId x : half.off_plane)
            {
              const double g = cone_quality(mesh, half, mesh.point(x), x);
              if (g >= min_gamma && g > best)
                best = g, apex = x;
            }
          if (apex != invalid_vertex)
            break;
          if (!solver)
            return false;
          // No apex that makes poor tets: a point near the plane spoils the
          // recovery of the faces around it.
          Point3 p;
          std::vector<std::size_t> violated;
          if (new_apex(mesh, half, middle, *solver, min_gamma, poor_gamma, p, violated))
            {
              apex = next_id;
              points.push_back(p);
              break;
            }
          if (growth == max_growth || !grow(mesh, half, other, violated))
            return false;
        }
      for (const Tri &f : half.faces)
        if (f[0] != apex && f[1] != apex && f[2] != apex)
          fresh.push_back({f[0], f[1], f[2], apex});
      return true;
    }
    /// Are all of @p faces and @p edges (sorted vertex sets) faces and
    /// edges of the tets @p fresh?
    bool
    keeps_constraints(const std::vector<Tet> &fresh, const std::vector<std::array<VertexId, 3>> &faces,
                      const std::vector<std::array<VertexId, 2>> &edges)
    {
      std::vector<std::array<VertexId, 3>> have_faces;
      std::vector<std::array<VertexId, 2>> have_edges;
      for (Tet t : fresh)
        {
          std::sort(t.begin(), t.end());
          for (unsigned int i = 0; i < 4; ++i)
            {
              have_faces.push_back({t[i == 0 ? 1 : 0], t[i <= 1 ? 2 : 1], t[i <= 2 ? 3 : 2]});
              for (unsigned int j = i + 1; j < 4; ++j)
                have_edges.push_back({t[i], t[j]});
            }
        }
      std::sort(have_faces.begin(), have_faces.end());
      std::sort(have_edges.begin(), have_edges.end());
      for (const auto &f : faces)
        if (!std::binary_search(have_faces.begin(), have_faces.end(), f))
          return false;
      for (const auto &e : edges)
        if (!std::binary_search(have_edges.begin(), have_edges.end(), e))
          return false;
      return true;
    }

    /// Edge s-t of a half's face, to flip first in the plane it shares with x (flat_blockers()).
    struct Blocker
    {
      VertexId s, t, x;
      auto
      operator<=>(const Blocker &) const = default;
    };

    /**
     * Why a vertex x of the half off the plane is no apex, where the cause
     * is flat: x lies in the plane of a face (s, t, w) of the half, across
     * its edge s-t from w, so that the cone's tet on that face has no
     * volume.  Flipping s-t to w-x in that plane takes the flat tet away.
     * Structured grids make such planes: on a box whose faces are split
     * 3 x 3, a face diagonal's half had the four points of a diagonal plane
     * of a grid cube on it, and took a new point (doc/recovery.md, session 24).
     */
    void
    flat_blockers(const TetMesh &mesh, const Half &half, const VertexId c, const VertexId d,
                  std::vector<Blocker> &found)
    {
      auto pt = [&](const VertexId v) -> const Point3 & { return mesh.point(v); };
      for (const VertexId x : half.off_plane)
        for (const Tri &f : half.faces)
          {
            if (f[0] == x || f[1] == x || f[2] == x || orient3d(pt(f[0]), pt(f[1]), pt(f[2]), pt(x)) != 0)
              continue;
            // A point off the face's plane, for sides within it.
            const VertexId o = orient3d(pt(f[0]), pt(f[1]), pt(f[2]), pt(c)) != 0 ? c : d;
            if (orient3d(pt(f[0]), pt(f[1]), pt(f[2]), pt(o)) == 0)
              continue;
            for (unsigned int k = 0; k < 3; ++k)
              {
                const VertexId s = f[k], t = f[(k + 1) % 3], w = f[(k + 2) % 3];
                if (orient3d(pt(s), pt(t), pt(o), pt(w)) * orient3d(pt(s), pt(t), pt(o), pt(x)) < 0)
                  found.push_back({std::min(s, t), std::max(s, t), x});
              }
          }
    }

    /// flip_in_plane() without its first flips of blockers: those it
    /// found, when no apex fills a half, go to @p blockers if given.
    PlaneFlip
    flip_once(TetMesh &mesh, const VertexId c, const VertexId d, const Point3 &in_plane, FeasibleRegionSolver *solver,
              const bool new_points, const std::function<bool(VertexId, VertexId)> &accept, const double min_gamma,
              std::vector<Blocker> *blockers)
    {
      PlaneFlip result;
      std::vector<TetId> scratch;
      const TetId t = find_edge_tet(mesh, c, d, scratch);
      if (t == invalid_tet)
        return {false, 0, "not an edge"};
      EdgeRing er;
      if (collect_edge_ring(mesh, t, local_edge(mesh.local_index(t, c), mesh.local_index(t, d)), er, 64) !=
          EdgeRingStatus::complete)
        return {false, 0, "a ghost, a constraint or too many tets around the edge"};
      // The two ring vertices in the plane.
      const std::size_t n = er.ring.size();
      std::size_t in[2] = {n, n}, n_in = 0;
      for (std::size_t i = 0; i < n; ++i)
        if (orient3d(mesh.point(c), mesh.point(d), in_plane, mesh.point(er.ring[i])) == 0)
          {
            if (n_in == 2)
              return {false, 0, "more than two ring vertices in the plane"};
            in[n_in++] = i;
          }
      if (n_in != 2)
        return {false, 0, "not two ring vertices in the plane"};
      const VertexId p = er.ring[in[0]], q = er.ring[in[1]];
      if (accept && !accept(p, q))
        return {false, 0, "not accepted"};
      // p-q must cross c-d inside both: the quad c-p-d-q strictly convex.
      // Orientations in the plane, read as orient3d against a ring vertex
      // off it.
      const Point3 &off = mesh.point(er.ring[(in[0] + 1) % n]);
      const Point3 &pc = mesh.point(c), &pd = mesh.point(d), &pp = mesh.point(p), &pq = mesh.point(q);
      if (orient3d(pp, pq, off, pc) * orient3d(pp, pq, off, pd) >= 0 ||
          orient3d(pc, pd, off, pp) * orient3d(pc, pd, off, pq) >= 0)
        return {false, 0, "the quadrilateral around the edge is not convex"};
      Half halves[2];
      if (!collect_half(mesh, er, in[0], in[1], {p, q, c}, {p, q, d}, halves[0]) ||
          !collect_half(mesh, er, in[1], in[0], {p, q, c}, {p, q, d}, halves[1]))
        return {false, 0, "an empty or flat half"};
      Point3 middle;
      for (unsigned int k = 0; k < 3; ++k)
        middle[k] = 0.5 * (pc[k] + pd[k]);
      std::vector<Point3> points;
      std::vector<Tet> fresh;
      const VertexId first_new = static_cast<VertexId>(mesh.n_vertices());
      for (unsigned int h = 0; h < 2; ++h)
        if (!cone_half(mesh, halves[h], halves[1 - h], middle, new_points ? solver : nullptr, min_gamma,
                       first_new + static_cast<VertexId>(points.size()), points, fresh))
          {
            if (blockers)
              flat_blockers(mesh, halves[h], c, d, *blockers);
            return {false, 0, "no cone fills a half"};
          }
      std::vector<TetId> cavity = halves[0].tets;
      cavity.insert(cavity.end(), halves[1].tets.begin(), halves[1].tets.end());
      // Every vertex stays in the mesh.
      std::vector<VertexId> before, after;
      for (const TetId x : cavity)
        for (const VertexId w : mesh.tet(x))
          before.push_back(w);
      for (const Tet &x : fresh)
        after.insert(after.end(), x.begin(), x.end());
      for (auto *list : {&before, &after})
        {
          std::sort(list->begin(), list->end());
          list->erase(std::unique(list->begin(), list->end()), list->end());
        }
      if (!std::includes(after.begin(), after.end(), before.begin(), before.end()))
        return {false, 0, "a vertex would leave the mesh"};
      std::vector<FaceRef> outside;
      std::vector<std::array<VertexId, 3>> faces;
      std::vector<std::array<VertexId, 2>> edges;
      record_cavity(mesh, cavity, outside, faces, edges);
      if (!cavity_pairs_up(mesh, fresh, outside))
        return {false, 0, "the cones do not fill the star"};
      // Growing can leave an edge or a face inside: no constraint may go.
      if (!keeps_constraints(fresh, faces, edges))
        return {false, 0, "a constrained edge or face would be lost"};
      for (const Point3 &x : points)
        mesh.add_vertex(x);
      replace_cavity(mesh, cavity, fresh, outside, faces, edges);
      result.done = true;
      result.new_points = static_cast<unsigned int>(points.size());
      return result;
    }
  } // namespace

  PlaneFlip
  flip_in_plane(TetMesh &mesh, const VertexId c, const VertexId d, const Point3 &in_plane,
                FeasibleRegionSolver *solver, const bool new_points,
                const std::function<bool(VertexId, VertexId)> &accept, const double min_gamma)
  {
    std::vector<Blocker> blockers;
    const PlaneFlip result =
      flip_once(mesh, c, d, in_plane, solver, new_points, accept, min_gamma, new_points ? nullptr : &blockers);
    if (result.done || blockers.empty())
      return result;
    // Without new points, a half whose apexes are blocked only by flat tets
    // may be freed by flipping the edges that make them flat, in their own
    // planes, one level deep.  Kept only if the flip of c-d then succeeds.
    std::sort(blockers.begin(), blockers.end());
    blockers.erase(std::unique(blockers.begin(), blockers.end()), blockers.end());
    mesh.begin_journal();
    for (const Blocker &b : blockers)
      if (flip_once(mesh, b.s, b.t, mesh.point(b.x), solver, false, {}, min_gamma, nullptr).done)
        {
          const PlaneFlip again = flip_once(mesh, c, d, in_plane, solver, false, accept, min_gamma, nullptr);
          if (again.done)
            {
              mesh.end_journal();
              return again;
            }
        }
    mesh.rollback();
    return result;
  }
} // namespace intact
