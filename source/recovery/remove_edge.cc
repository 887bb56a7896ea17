#include <intact/geometry/predicates.h>
#include <intact/geometry/projection.h>
#include <intact/geometry/quality.h>
#include <intact/mesh/edge_ring.h>
#include <intact/mesh/find_simplex.h>
#include <intact/recovery/relink_cavity.h>
#include <intact/recovery/remove_edge.h>

#include <limits>

namespace intact
{
  namespace
  {
    constexpr double invalid = -std::numeric_limits<double>::infinity();

    /// The two tets on ring triangle (i, j, k), oriented; quality, or invalid.
    struct TrianglePair
    {
      std::array<VertexId, 4> top, bottom;
      double quality;
    };

    TrianglePair
    pair_on(const TetMesh &mesh, const EdgeRing &r, const bool flip_order, unsigned int i, unsigned int j,
            unsigned int k, const QualityMeasure measure)
    {
      const VertexId a = r.ring[i], b = flip_order ? r.ring[k] : r.ring[j], c = flip_order ? r.ring[j] : r.ring[k];
      TrianglePair p{{a, b, c, r.u}, {a, c, b, r.v}, invalid};
      auto pt = [&](VertexId x) -> const Point3 & { return mesh.point(x); };
      if (orient3d(pt(a), pt(b), pt(c), pt(r.u)) <= 0 || orient3d(pt(a), pt(c), pt(b), pt(r.v)) <= 0)
        return p;
      if (measure == QualityMeasure::gamma)
        p.quality = std::min(gamma_quality(pt(a), pt(b), pt(c), pt(r.u)), gamma_quality(pt(a), pt(c), pt(b), pt(r.v)));
      else // the worst angle of the two is that of the larger cosine
        p.quality = dihedral_degrees(
          std::max(min_dihedral_cosine(pt(a), pt(b), pt(c), pt(r.u)), min_dihedral_cosine(pt(a), pt(c), pt(b), pt(r.v))));
      return p;
    }
  } // namespace

  EdgeRemovalResult
  remove_edge(TetMesh &mesh, const TetId t, const unsigned int edge, const double min_quality_to_beat,
              const unsigned int max_ring, const bool mesh_may_be_folded, const QualityMeasure measure,
              const std::array<Point3, 2> *keep_clear, const std::vector<std::array<Point3, 3>> *keep_face_clear)
  {
    EdgeRing r;
    EdgeRemovalResult result;
    switch (collect_edge_ring(mesh, t, edge, r, max_ring))
      {
        case EdgeRingStatus::complete:
          break;
        case EdgeRingStatus::ghost:
          result.status = FlipStatus::ghost;
          return result;
        case EdgeRingStatus::constrained:
          result.status = FlipStatus::constrained;
          return result;
        case EdgeRingStatus::too_long:
          result.status = FlipStatus::wrong_configuration;
          return result;
      }
    return remove_edge(mesh, r, min_quality_to_beat, mesh_may_be_folded, measure, keep_clear, keep_face_clear);
  }

  EdgeRemovalResult
  remove_edge(TetMesh &mesh, const EdgeRing &r, const double min_quality_to_beat, const bool mesh_may_be_folded,
              const QualityMeasure measure, const std::array<Point3, 2> *keep_clear,
              const std::vector<std::array<Point3, 3>> *keep_face_clear)
  {
    EdgeRemovalResult result;
    const unsigned int n = static_cast<unsigned int>(r.ring.size());
    result.n_removed = n;
    // Sense of the ring around u -> v (see doc/architecture.md): ring-order
    // triangles see u on their positive side when orient(u, v, r0, r1) < 0.
    const bool flip_order = orient3d(mesh.point(r.u), mesh.point(r.v), mesh.point(r.ring[0]), mesh.point(r.ring[1])) > 0;

    // best[i][j]: the best worst-quality of triangulating ring[i..j]; choice[i][j]: its apex.
    std::vector<double> best(n * n, invalid);
    // A diagonal of the ring that is already a mesh edge (possible only next
    // to flat or inverted tets, §4) would be a non-manifold edge.
    std::vector<TetId> scratch;
    std::vector<signed char> exists(n * n, -1);
    auto diagonal_exists = [&](unsigned int i, unsigned int j) {
      if (exists[i * n + j] < 0)
        exists[i * n + j] = find_edge_tet(mesh, r.ring[i], r.ring[j], scratch) != invalid_tet;
      return exists[i * n + j] == 1;
    };
    // With a segment to keep clear, a ring triangle or a face over a
    // diagonal that the segment passes through makes its pair invalid.
    std::vector<signed char> pierced(keep_clear ? n * n : 0, -1);
    auto passes = [&](VertexId a, VertexId b, VertexId c) {
      return segment_passes_through_triangle((*keep_clear)[0], (*keep_clear)[1], mesh.point(a), mesh.point(b),
                                             mesh.point(c));
    };
    auto diagonal_pierced = [&](unsigned int i, unsigned int j) {
      if (j == i + 1 || (i == 0 && j == n - 1))
        return false; // a side of the ring: its faces are there already
      if (pierced[i * n + j] < 0)
        pierced[i * n + j] = passes(r.ring[i], r.ring[j], r.u) || passes(r.ring[i], r.ring[j], r.v);
      return pierced[i * n + j] == 1;
    };
    // With triangles to keep clear, a diagonal through one makes every
    // pair on it invalid.
    std::vector<signed char> crosses(keep_face_clear ? n * n : 0, -1);
    auto diagonal_crosses = [&](unsigned int i, unsigned int j) {
      if (j == i + 1 || (i == 0 && j == n - 1))
        return false;
      if (crosses[i * n + j] < 0)
        crosses[i * n + j] = passes_through_any(*keep_face_clear, mesh.point(r.ring[i]), mesh.point(r.ring[j]));
      return crosses[i * n + j] == 1;
    };
    auto kept_clear = [&](unsigned int i, unsigned int k, unsigned int j) {
      if (keep_face_clear && (diagonal_crosses(i, k) || diagonal_crosses(k, j) || diagonal_crosses(i, j)))
        return false;
      return !keep_clear || (!diagonal_pierced(i, k) && !diagonal_pierced(k, j) && !diagonal_pierced(i, j) &&
                             !passes(r.ring[i], r.ring[k], r.ring[j]));
    };
    std::vector<unsigned int> choice(n * n, 0);
    for (unsigned int i = 0; i + 1 < n; ++i)
      best[i * n + i + 1] = std::numeric_limits<double>::infinity();
    for (unsigned int length = 2; length < n; ++length)
      for (unsigned int i = 0; i + length < n; ++i)
        {
          const unsigned int j = i + length;
          if (mesh_may_be_folded && !(i == 0 && j == n - 1) && diagonal_exists(i, j))
            continue;
          for (unsigned int k = i + 1; k < j; ++k)
            {
              // A candidate that can beat neither this cell's best nor the
              // quality to beat changes nothing: its tets are not evaluated.
              const double sub = std::min(best[i * n + k], best[k * n + j]);
              if (sub == invalid || !(sub > best[i * n + j]) || !(sub > min_quality_to_beat) ||
                  !kept_clear(i, k, j))
                continue;
              const double q = std::min(sub, pair_on(mesh, r, flip_order, i, k, j, measure).quality);
              if (q > best[i * n + j])
                {
                  best[i * n + j] = q;
                  choice[i * n + j] = k;
                }
            }
        }
    const double q = best[0 * n + n - 1];
    if (q == invalid || !(q > min_quality_to_beat))
      {
        result.status = FlipStatus::not_convex;
        return result;
      }

    std::vector<std::array<VertexId, 4>> fresh;
    std::vector<std::pair<unsigned int, unsigned int>> stack = {{0, n - 1}};
    while (!stack.empty())
      {
        const auto [i, j] = stack.back();
        stack.pop_back();
        if (j - i < 2)
          continue;
        const unsigned int k = choice[i * n + j];
        const TrianglePair p = pair_on(mesh, r, flip_order, i, k, j, measure);
        fresh.push_back(p.top);
        fresh.push_back(p.bottom);
        stack.push_back({i, k});
        stack.push_back({k, j});
      }

    std::vector<FaceRef> outside;
    std::vector<std::array<VertexId, 3>> faces;
    std::vector<std::array<VertexId, 2>> edges;
    record_cavity(mesh, r.tets, outside, faces, edges);
    if (mesh_may_be_folded && !cavity_pairs_up(mesh, fresh, outside))
      {
        result.status = FlipStatus::wrong_configuration;
        return result;
      }
    for (std::size_t i = 0; i < fresh.size(); ++i)
      {
        if (i < r.tets.size())
          {
            mesh.set_vertices(r.tets[i], fresh[i]);
            mesh.set_flags(r.tets[i], 0);
            result.tets.push_back(r.tets[i]);
          }
        else
          result.tets.push_back(mesh.create_tet(fresh[i][0], fresh[i][1], fresh[i][2], fresh[i][3]));
      }
    for (std::size_t i = fresh.size(); i < r.tets.size(); ++i)
      mesh.delete_tet(r.tets[i]);
    relink_cavity(mesh, result.tets, outside, faces, edges);
    result.status = FlipStatus::done;
    result.min_quality = q;
    return result;
  }
} // namespace intact
