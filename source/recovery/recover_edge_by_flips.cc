#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/recovery/flip_23.h>
#include <intact/recovery/recover_edge_by_flips.h>
#include <intact/recovery/remove_edge.h>
#include <intact/recovery/remove_edge_recursively.h>

#include "recovery/segment_crossing.h"

#include <algorithm>

namespace intact
{
  namespace
  {
    /**
     * Tries to remove the edge of t between its local vertices a and b,
     * directly, else recursively (remove_edge_recursively()) with
     * @p depth - 1 levels, whose flips are taken back if the edge stays.
     * The budgets double with the depth (64, 128, 256 flips and tries):
     * a deeper search needs more, and runs only where a shallower failed.
     * Linear budgets with depths up to 6 left cheese.off 261 edges
     * instead of 373 but took 5.6 s in the flips (doc/recovery.md).
     */
    bool
    try_remove_edge(TetMesh &mesh, const TetId t, const unsigned int a, const unsigned int b, const unsigned int depth,
                    const std::array<Point3, 2> *segment)
    {
      if (remove_edge(mesh, t, local_edge(a, b), -1.0, 16, false, QualityMeasure::gamma, segment).status ==
          FlipStatus::done)
        return true;
      if (depth == 0)
        return false;
      RecursiveRemovalLimits limits;
      limits.max_level = depth - 1;
      limits.flip_budget = limits.try_budget = 32u << std::min(depth, 6u);
      limits.keep_clear = segment;
      mesh.begin_journal();
      const bool removed = remove_edge_recursively(mesh, t, mesh.vertex(t, a), mesh.vertex(t, b), limits);
      if (removed)
        mesh.end_journal();
      else
        mesh.rollback();
      return removed;
    }

    /// The walk from u: flips away what the segment crosses first on leaving u.
    EdgeRecovery
    recover_edge_from(TetMesh &mesh, const VertexId u, const VertexId v, const unsigned int max_flips,
                      const unsigned int depth, const bool eligibility)
    {
      EdgeRecovery result;
      std::vector<TetId> star;
      const std::array<Point3, 2> points = {mesh.point(u), mesh.point(v)};
      const std::array<Point3, 2> *segment = eligibility ? &points : nullptr;
      while (true)
        {
          if (mark_edge_constrained(mesh, u, v, star))
            {
              result.status = EdgeRecovery::Status::recovered;
              return result;
            }
          if (result.n_flips >= max_flips)
            {
              result.reason = "gave up after " + std::to_string(max_flips) + " flips";
              return result;
            }
          const internal::Crossing c = internal::find_crossing(mesh, u, v, star);
          if (c.tet == invalid_tet)
            {
              result.reason = "the segment leaves the convex hull";
              result.status = EdgeRecovery::Status::blocked;
              return result;
            }
          bool progress = false;
          if (c.n_zero >= 2)
            {
              // v is on the line of an edge from u: the segment passes
              // through the edge's other end, a vertex of the mesh.
              result.status = EdgeRecovery::Status::blocked;
              result.reason = "the segment passes through another vertex";
              return result;
            }
          if (c.n_zero == 1)
            {
              // The segment runs inside the face of t opposite the zero-sign
              // vertex, which holds u, and leaves it through that face's far
              // edge: remove that edge.
              unsigned int zero = 0;
              while (zero == c.face || c.sign[zero] != 0)
                ++zero;
              unsigned int others[2], n = 0;
              for (unsigned int k = 0; k < 4; ++k)
                if (k != c.face && k != zero)
                  others[n++] = k;
              progress = try_remove_edge(mesh, c.tet, others[0], others[1], depth, segment);
            }
          else
            {
              progress = flip_23(mesh, make_face(c.tet, c.face)).status == FlipStatus::done;
              for (unsigned int a = 0; a < 4 && !progress; ++a)
                for (unsigned int b = a + 1; b < 4 && !progress; ++b)
                  if (a != c.face && b != c.face)
                    progress = try_remove_edge(mesh, c.tet, a, b, depth, segment);
            }
          if (!progress)
            {
              result.reason = "no flip removes the face or edge the segment crosses next";
              return result;
            }
          ++result.n_flips;
        }
    }

  } // namespace

  EdgeRecovery
  recover_edge_by_flips(TetMesh &mesh, const VertexId u, const VertexId v, const unsigned int max_flips,
                        const unsigned int depth, const bool eligibility)
  {
    // A walk stuck at u's end may go through from v's: the first crossings
    // differ (hand.off is recovered so, doc/recovery.md).  Flipping further
    // along the segment as well (TetGen's "full search") left more edges
    // missing on the corpus (hammer.obj 459 instead of 353), and was dropped.
    EdgeRecovery r = recover_edge_from(mesh, u, v, max_flips, depth, eligibility);
    if (r.status == EdgeRecovery::Status::stuck)
      {
        const unsigned int n = r.n_flips;
        r = recover_edge_from(mesh, v, u, max_flips, depth, eligibility);
        r.n_flips += n;
      }
    return r;
  }
} // namespace intact
