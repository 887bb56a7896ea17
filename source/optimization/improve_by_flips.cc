#include <intact/geometry/quality.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/edge_ring.h>
#include <intact/optimization/improve_by_flips.h>
#include <intact/optimization/mesh_changes.h>
#include <intact/recovery/flip_23.h>
#include <intact/recovery/remove_edge.h>

#include "optimization/tet_angle.h"

#include <algorithm>

namespace intact
{
  namespace
  {
    /// internal::tet_min_dihedral_cosine(), through @p cache if there is one.
    double
    min_cosine(const TetMesh &mesh, const TetId t, PoorTetCache *cache)
    {
      return cache ? cache->min_dihedral_cosine(mesh, t) : internal::tet_min_dihedral_cosine(mesh, t);
    }

    bool
    try_edge_removals(TetMesh &mesh, const TetId t, EdgeRing &ring, PoorTetCache *cache, std::vector<TetId> *made)
    {
      for (unsigned int e = 0; e < 6; ++e)
        {
          if (is_edge_constrained(mesh, t, e) ||
              collect_edge_ring(mesh, t, e, ring, 12) != EdgeRingStatus::complete)
            continue;
          // internal::worst_min_dihedral() of the ring.
          double largest = -1;
          for (const TetId u : ring.tets)
            largest = std::max(largest, min_cosine(mesh, u, cache));
          const double worst = dihedral_degrees(largest);
          const EdgeRemovalResult r = remove_edge(mesh, ring, worst, false, QualityMeasure::min_dihedral);
          if (r.status == FlipStatus::done)
            {
              if (cache)
                for (const TetId u : r.tets)
                  cache->forget(u);
              if (made)
                *made = r.tets;
              return true;
            }
        }
      return false;
    }

    /// The 2-3 flip of face @p f of @p t if its three tets beat the two.
    bool
    try_flip_23(TetMesh &mesh, const TetId t, const unsigned int f, PoorTetCache *cache, std::vector<TetId> *made)
    {
      const FaceRef r = make_face(t, f);
      const TetId u = tet_of(mesh.neighbor(t, f));
      if (is_face_constrained(mesh, r) || mesh.is_ghost(u))
        return false;
      const auto &fv = tet_numbering::face_vertex[f];
      const Point3 &a = mesh.point(mesh.vertex(t, fv[0])), &b = mesh.point(mesh.vertex(t, fv[1])),
                   &c = mesh.point(mesh.vertex(t, fv[2]));
      const Point3 &d = mesh.point(mesh.vertex(t, f)), &e = mesh.point(mesh.vertex(u, face_of(mesh.neighbor(t, f))));
      // (a, b, c) sees d on its positive side; replacing one face vertex by
      // e gives the three new tets.
      if (gamma_quality(a, b, e, d) <= 0 || gamma_quality(b, c, e, d) <= 0 || gamma_quality(c, a, e, d) <= 0)
        return false;
      const double after = dihedral_degrees(
        std::max({min_dihedral_cosine(a, b, e, d), min_dihedral_cosine(b, c, e, d), min_dihedral_cosine(c, a, e, d)}));
      const double before = dihedral_degrees(std::max(min_cosine(mesh, t, cache), min_cosine(mesh, u, cache)));
      if (!(after > before))
        return false;
      const Flip23Result flipped = flip_23(mesh, r);
      if (flipped.status != FlipStatus::done)
        return false;
      if (cache)
        for (const TetId w : flipped.tets)
          cache->forget(w);
      if (made)
        made->assign(flipped.tets.begin(), flipped.tets.end());
      return true;
    }
  } // namespace

  TetFlip
  improve_tet_by_flips(TetMesh &mesh, const TetId t, EdgeRing &ring, PoorTetCache *cache, std::vector<TetId> *made)
  {
    if (try_edge_removals(mesh, t, ring, cache, made))
      return TetFlip::edge_removal;
    for (unsigned int f = 0; f < 4; ++f)
      if (try_flip_23(mesh, t, f, cache, made))
        return TetFlip::flip_23;
    return TetFlip::none;
  }

  FlipImprovement
  improve_by_flips(TetMesh &mesh, const double dihedral_bound, const std::vector<char> *active, PoorTetCache *cache)
  {
    FlipImprovement done;
    EdgeRing ring;
    const double cos_bound = internal::cosine_of_degrees(dihedral_bound);
    const unsigned int k = cache ? cache->index_of(dihedral_bound) : 2;
    auto poor = [&](const TetId t) {
      return k < 2 ? cache->below(mesh, t, k) : internal::tet_dihedral_below(mesh, t, cos_bound);
    };
    const TetId n = static_cast<TetId>(mesh.n_tet_slots());
    for (TetId t = 0; t < n; ++t)
      {
        if (mesh.is_deleted(t) || mesh.is_ghost(t) || (active && !has_touched_vertex(mesh, t, *active)) ||
            !poor(t))
          continue;
        const TetFlip flip = improve_tet_by_flips(mesh, t, ring, cache);
        done.edge_removals += flip == TetFlip::edge_removal;
        done.flips_23 += flip == TetFlip::flip_23;
      }
    return done;
  }
} // namespace intact
