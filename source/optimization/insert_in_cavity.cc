#include <intact/geometry/quality.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/edge_ring.h>
#include <intact/mesh/vertex_star.h>
#include <intact/optimization/insert_in_cavity.h>
#include <intact/recovery/relink_cavity.h>
#include <intact/relocation/relocate_point.h>

#include "mesh/orient_replacing.h"
#include "optimization/cavity_edges.h"
#include "optimization/tet_angle.h"

#include <algorithm>
#include <bitset>

namespace intact
{
  namespace
  {
    /// The faces of the cavity that look outside it, as (tet, face); empty
    /// if a constrained face lies inside or a ghost is in it.
    std::vector<FaceRef>
    cavity_boundary(TetMesh &mesh, const std::vector<TetId> &cavity)
    {
      std::vector<FaceRef> boundary;
      for (const TetId t : cavity)
        mesh.set_flags(t, mesh.flags(t) | TetMesh::mark_a);
      bool ok = true;
      for (const TetId t : cavity)
        {
          ok = ok && !mesh.is_ghost(t);
          for (unsigned int f = 0; f < 4 && ok; ++f)
            {
              const TetId u = tet_of(mesh.neighbor(t, f));
              if (!(mesh.flags(u) & TetMesh::mark_a))
                boundary.push_back(make_face(t, f));
              else if (is_face_constrained(mesh, make_face(t, f)))
                ok = false;
            }
        }
      for (const TetId t : cavity)
        mesh.set_flags(t, mesh.flags(t) & ~TetMesh::mark_a);
      if (!ok)
        boundary.clear();
      return boundary;
    }

    /// Every constrained edge of the cavity is an edge of a boundary face.
    bool
    edges_survive(const TetMesh &mesh, const std::vector<TetId> &cavity, const std::vector<FaceRef> &boundary)
    {
      std::vector<std::array<VertexId, 2>> kept;
      for (const FaceRef r : boundary)
        {
          const auto &fv = tet_numbering::face_vertex[face_of(r)];
          for (int i = 0; i < 3; ++i)
            {
              VertexId a = mesh.vertex(tet_of(r), fv[i]), b = mesh.vertex(tet_of(r), fv[(i + 1) % 3]);
              kept.push_back({std::min(a, b), std::max(a, b)});
            }
        }
      std::sort(kept.begin(), kept.end());
      for (const TetId t : cavity)
        for (unsigned int e = 0; e < 6; ++e)
          if (is_edge_constrained(mesh, t, e))
            {
              const VertexId a = mesh.vertex(t, tet_numbering::edge_vertex[e][0]),
                             b = mesh.vertex(t, tet_numbering::edge_vertex[e][1]);
              if (!std::binary_search(kept.begin(), kept.end(), std::array<VertexId, 2>{std::min(a, b), std::max(a, b)}))
                return false;
            }
      return true;
    }

    /// Every vertex of the cavity is on its boundary (but @p moved, which
    /// must not be): a grown cavity may swallow a vertex's whole star, and
    /// that vertex would be lost.
    bool
    vertices_survive(const TetMesh &mesh, const std::vector<TetId> &cavity, const std::vector<FaceRef> &boundary,
                     const VertexId moved)
    {
      std::vector<VertexId> all, kept;
      for (const TetId t : cavity)
        for (unsigned int i = 0; i < 4; ++i)
          all.push_back(mesh.vertex(t, i));
      for (const FaceRef r : boundary)
        for (const unsigned int i : tet_numbering::face_vertex[face_of(r)])
          kept.push_back(mesh.vertex(tet_of(r), i));
      for (auto *v : {&all, &kept})
        {
          std::sort(v->begin(), v->end());
          v->erase(std::unique(v->begin(), v->end()), v->end());
        }
      if (moved == invalid_vertex)
        return all == kept;
      const auto at = std::lower_bound(all.begin(), all.end(), moved);
      if (at == all.end() || *at != moved || std::binary_search(kept.begin(), kept.end(), moved))
        return false;
      all.erase(at);
      return all == kept;
    }

    /// Is every tet around @p v in @p cavity?
    bool
    star_inside(TetMesh &mesh, const std::vector<TetId> &cavity, const VertexId v)
    {
      std::vector<TetId> star;
      collect_vertex_star(mesh, v, star);
      for (const TetId t : star)
        if (std::find(cavity.begin(), cavity.end(), t) == cavity.end())
          return false;
      return true;
    }
  } // namespace

  VertexId
  insert_in_cavity(TetMesh &mesh, const std::vector<TetId> &cavity, const Point3 &p, const VertexId moved)
  {
    const std::vector<FaceRef> boundary = cavity_boundary(mesh, cavity);
    if (boundary.empty() || !edges_survive(mesh, cavity, boundary) ||
        !vertices_survive(mesh, cavity, boundary, moved) ||
        (moved != invalid_vertex && !star_inside(mesh, cavity, moved)))
      return invalid_vertex;
    for (const FaceRef r : boundary)
      if (internal::orient_replacing(mesh, tet_of(r), face_of(r), p) <= 0)
        return invalid_vertex;
    std::vector<std::array<VertexId, 4>> fresh;
    const VertexId v = moved == invalid_vertex ? mesh.add_vertex(p) : moved;
    mesh.set_point(v, p);
    for (const FaceRef r : boundary)
      {
        std::array<VertexId, 4> t = mesh.tet(tet_of(r));
        t[face_of(r)] = v;
        fresh.push_back(t);
      }
    std::vector<FaceRef> outside;
    std::vector<std::array<VertexId, 3>> faces;
    std::vector<std::array<VertexId, 2>> edges;
    record_cavity(mesh, cavity, outside, faces, edges);
    replace_cavity(mesh, cavity, fresh, outside, faces, edges);
    return v;
  }

  namespace
  {
    /// Adds to @p cavity the real neighbours of its tets across unconstrained faces.
    void
    grow(const TetMesh &mesh, std::vector<TetId> &cavity)
    {
      const std::size_t n = cavity.size();
      for (std::size_t i = 0; i < n; ++i)
        for (unsigned int f = 0; f < 4; ++f)
          {
            const TetId u = tet_of(mesh.neighbor(cavity[i], f));
            if (!is_face_constrained(mesh, make_face(cavity[i], f)) && !mesh.is_ghost(u) &&
                std::find(cavity.begin(), cavity.end(), u) == cavity.end())
              cavity.push_back(u);
          }
    }
  } // namespace

  double
  cone_dihedral_bound(const TetMesh &mesh, const std::vector<TetId> &cavity)
  {
    return internal::sharpest_cavity_edge(mesh, cavity).bound;
  }

  namespace
  {
    /// The point that best_cavity_point() puts in @p cavity, if any.
    CavityPoint
    best_point_in(TetMesh &mesh, std::vector<TetId> cavity, FeasibleRegionSolver &solver)
    {
      CavityPoint best;
      const std::vector<FaceRef> boundary = cavity_boundary(mesh, cavity);
      if (boundary.empty())
        return best;
      StarBoundary star;
      Point3 centroid{0, 0, 0};
      for (const FaceRef r : boundary)
        {
          const auto &fv = tet_numbering::face_vertex[face_of(r)];
          const VertexId *w = mesh.vertices(tet_of(r));
          star.faces.push_back({mesh.point(w[fv[0]]), mesh.point(w[fv[1]]), mesh.point(w[fv[2]])});
          for (int k = 0; k < 3; ++k)
            centroid[k] += mesh.point(w[fv[0]])[k] / boundary.size();
        }
      const Relocation r = relocate_point(star, centroid, solver, {false, RegionPoint::chebyshev_centre});
      if (r.status != Relocation::Status::moved)
        return best;
      best.cavity = std::move(cavity);
      best.point = r.position;
      best.min_dihedral = min_dihedral(star, r.position);
      best.min_gamma = min_quality(star, r.position);
      return best;
    }

    /**
     * best_cavity_point(), with the cavity's angles taken into @p angles
     * when only_if_better.  A caller that grows one seed by more and more
     * layers passes the same object: each cavity begins with the one
     * before (grow() appends), so each tet's angles are computed once.
     */
    CavityPoint
    best_cavity_point_with(TetMesh &mesh, const std::vector<TetId> &seed, const unsigned int layers,
                           FeasibleRegionSolver &solver, const std::size_t max_tets, const bool only_if_better,
                           internal::CavityAngles &angles)
    {
      std::vector<TetId> cavity = seed;
      for (unsigned int layer = 0; layer < layers; ++layer)
        grow(mesh, cavity);
      if (cavity.size() > max_tets)
        return {};
      if (only_if_better)
        {
          angles.update(mesh, cavity);
          // A margin for rounding: the bound is a sum of computed angles.
          if (angles.sharpest().bound + 1e-9 < angles.worst_min_dihedral())
            return {};
        }
      return best_point_in(mesh, std::move(cavity), solver);
    }
  } // namespace

  CavityPoint
  best_cavity_point(TetMesh &mesh, const std::vector<TetId> &seed, const unsigned int layers,
                    FeasibleRegionSolver &solver, const std::size_t max_tets, const bool only_if_better)
  {
    internal::CavityAngles angles;
    return best_cavity_point_with(mesh, seed, layers, solver, max_tets, only_if_better, angles);
  }

  VertexId
  remove_by_insertion(TetMesh &mesh, const TetId t, FeasibleRegionSolver &solver, const bool all_fixed)
  {
    // One layer of neighbours, then two, then three: next to a flat cap the
    // neighbours are often flat too, and the region that sees one layer is
    // a sliver (am.off: inradius 1e-8).
    internal::CavityAngles grown;
    for (unsigned int layers = 1; layers <= 3; ++layers)
      {
        const CavityPoint c = best_cavity_point_with(mesh, {t}, layers, solver, 96, true, grown);
        if (!c.cavity.empty() && c.min_dihedral > grown.worst_min_dihedral())
          return insert_in_cavity(mesh, c.cavity, c.point);
      }
    // A flat cap on two nearly coplanar boundary faces has an inner edge
    // with a dihedral angle near 180 degrees, reflex in every cavity that
    // holds only some of the tets around it: the region that sees such a
    // cavity is empty or a sliver (am.off with plane flips: 2.5e-5 degrees
    // left).  The whole star of that edge is star-shaped from the edge's
    // interior, so it is tried as the cavity.  Only for caps of two or
    // more boundary faces, or of four boundary vertices (eight.off: a
    // sliver of one boundary face): for every tet of one boundary face,
    // hammer.obj took three times the insertions (doc/quality.md).
    if (!all_fixed && std::bitset<4>(mesh.flags(t) & 0xFu).count() < 2)
      return invalid_vertex;
    const auto angles = dihedral_angles(mesh.point(mesh.vertex(t, 0)), mesh.point(mesh.vertex(t, 1)),
                                        mesh.point(mesh.vertex(t, 2)), mesh.point(mesh.vertex(t, 3)));
    for (unsigned int e = 0; e < 6; ++e)
      {
        if (angles[e] < 90 || is_edge_constrained(mesh, t, e))
          continue;
        EdgeRing ring;
        if (collect_edge_ring(mesh, t, e, ring, 32) != EdgeRingStatus::complete)
          continue;
        internal::CavityAngles around;
        for (unsigned int layers = 0; layers <= 1; ++layers)
          {
            const CavityPoint c = best_cavity_point_with(mesh, ring.tets, layers, solver, 96, true, around);
            if (!c.cavity.empty() && c.min_dihedral > around.worst_min_dihedral())
              return insert_in_cavity(mesh, c.cavity, c.point);
          }
        // The ring opened at its sharpest edges, whole stars at a time, until
        // a cone could beat its worst tet: a cap whose sharp angle is at a
        // boundary edge holds only part of that edge's interior angle
        // (helmet.off: 1.05 degrees of 137).
        std::vector<TetId> cavity = ring.tets;
        internal::CavityAngles cavity_angles;
        for (unsigned int k = 0; k < 4 && cavity.size() <= 96; ++k)
          {
            cavity_angles.update(mesh, cavity);
            const internal::SharpEdge sharp = cavity_angles.sharpest();
            const double worst = cavity_angles.worst_min_dihedral();
            if (sharp.bound + 1e-9 >= worst)
              {
                // The bound was just checked: not again inside.  With no
                // layer added, the point's cavity is this one.
                const CavityPoint c = best_cavity_point(mesh, cavity, 0, solver, 96, false);
                if (!c.cavity.empty() && c.min_dihedral > 2 * worst)
                  return insert_in_cavity(mesh, c.cavity, c.point);
                break;
              }
            if (internal::add_edge_star(mesh, cavity, sharp.a, sharp.b) == 0)
              break;
          }
      }
    return invalid_vertex;
  }
} // namespace intact
