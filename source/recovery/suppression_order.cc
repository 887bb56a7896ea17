#include <intact/mesh/constraints.h>
#include <intact/mesh/vertex_star.h>
#include <intact/recovery/suppression_order.h>

#include <algorithm>

namespace intact
{
  std::vector<VertexId>
  edge_suppression_order(const std::vector<VertexId> &chain, const SteinerOrder order, std::mt19937 &random)
  {
    std::vector<VertexId> points;
    if (chain.size() < 3)
      return points;
    if (order == SteinerOrder::random)
      {
        points.assign(chain.begin() + 1, chain.end() - 1);
        std::shuffle(points.begin(), points.end(), random);
        return points;
      }
    // S1 is chain[1]: first the odd positions, then the even ones.
    for (const std::size_t first : {std::size_t(1), std::size_t(2)})
      for (std::size_t i = first; i + 1 < chain.size(); i += 2)
        points.push_back(chain[i]);
    return points;
  }

  unsigned int
  steiner_weight(TetMesh &mesh, const BoundaryConstraints &bc, const std::uint32_t facet, const VertexId s,
                 std::vector<TetId> &scratch)
  {
    const auto &on_facet = bc.facet_steiner[facet];
    std::vector<VertexId> neighbours;
    scratch.clear();
    collect_vertex_star(mesh, s, scratch);
    for (const TetId t : scratch)
      for (unsigned int f = 0; f < 4; ++f)
        if (mesh.vertex(t, f) != s && is_face_constrained(mesh, make_face(t, f)))
          for (const unsigned int i : tet_numbering::face_vertex[f])
            {
              const VertexId v = mesh.vertex(t, i);
              if (v != s && std::find(on_facet.begin(), on_facet.end(), v) != on_facet.end())
                neighbours.push_back(v);
            }
    std::sort(neighbours.begin(), neighbours.end());
    return static_cast<unsigned int>(std::unique(neighbours.begin(), neighbours.end()) - neighbours.begin());
  }
} // namespace intact
