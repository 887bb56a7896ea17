#include <intact/geometry/predicates.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/edge_ring.h>
#include <intact/mesh/find_simplex.h>
#include <intact/recovery/flip_23.h>
#include <intact/recovery/remove_edge.h>
#include <intact/recovery/remove_edge_recursively.h>

#include <vector>

namespace intact
{
  namespace
  {
    /// Whether the 2-3 flip of face u-v-ring[i] (new edge before-after)
    /// makes a face that segment s passes through.
    bool
    makes_pierced_face(const TetMesh &mesh, const std::array<Point3, 2> &s, const VertexId before,
                       const VertexId after, const EdgeRing &ring, const std::size_t i)
    {
      for (const VertexId x : {ring.u, ring.v, ring.ring[i]})
        if (segment_passes_through_triangle(s[0], s[1], mesh.point(before), mesh.point(after), mesh.point(x)))
          return true;
      return false;
    }

    /// One 2-3 flip on a face a-b-p of the ring, or the removal of a
    /// blocking edge a-p or b-p one level deeper; false, with the mesh
    /// unchanged, if neither works.
    bool
    shrink_ring(TetMesh &mesh, const EdgeRing &ring, RecursiveRemovalLimits &limits, const unsigned int level)
    {
      const std::size_t n = ring.ring.size();
      // Face u-v-ring[i] is the face of tets[i] opposite ring[i - 1].
      for (std::size_t i = 0; i < n; ++i)
        {
          const TetId t = ring.tets[i];
          const VertexId before = ring.ring[(i + n - 1) % n], after = ring.ring[(i + 1) % n];
          if (limits.keep_clear && makes_pierced_face(mesh, *limits.keep_clear, before, after, ring, i))
            continue;
          const FaceRef f = make_face(t, mesh.local_index(t, before));
          if (flip_23(mesh, f).status == FlipStatus::done)
            {
              --limits.flip_budget;
              return true;
            }
        }
      if (level == limits.max_level)
        return false;
      for (std::size_t i = 0; i < n; ++i)
        for (const VertexId x : {ring.u, ring.v})
          {
            if (limits.flip_budget == 0 || limits.try_budget == 0)
              return false;
            // tets[i] holds x and ring[i]; a try that fails is rolled
            // back, so the ring stays as collected.
            mesh.begin_journal();
            if (remove_edge_recursively(mesh, ring.tets[i], x, ring.ring[i], limits, level + 1))
              {
                mesh.end_journal();
                return true;
              }
            mesh.rollback();
          }
      return false;
    }
  } // namespace

  bool
  remove_edge_recursively(TetMesh &mesh, TetId t, const VertexId a, const VertexId b,
                          RecursiveRemovalLimits &limits, const unsigned int level)
  {
    if (limits.try_budget == 0)
      return false;
    --limits.try_budget;
    std::vector<TetId> scratch;
    for (unsigned int round = 0; limits.flip_budget > 0 && round <= 16; ++round)
      {
        if (t == invalid_tet)
          {
            t = find_edge_tet(mesh, a, b, scratch, true);
            if (t == invalid_tet)
              return find_edge_tet(mesh, a, b, scratch) == invalid_tet;
          }
        const unsigned int e = local_edge(mesh.local_index(t, a), mesh.local_index(t, b));
        if (is_edge_constrained(mesh, t, e))
          return false;
        if (remove_edge(mesh, t, e, -1.0, 16, false, QualityMeasure::gamma, limits.keep_clear).status ==
            FlipStatus::done)
          {
            --limits.flip_budget;
            return true;
          }
        EdgeRing ring;
        if (collect_edge_ring(mesh, t, e, ring) != EdgeRingStatus::complete ||
            !shrink_ring(mesh, ring, limits, level))
          return false;
        t = invalid_tet;
      }
    return false;
  }
} // namespace intact
