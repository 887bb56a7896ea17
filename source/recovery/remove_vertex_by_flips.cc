#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/mesh/vertex_star.h>
#include <intact/recovery/collapse_point.h>
#include <intact/recovery/remove_edge.h>
#include <intact/recovery/remove_vertex_by_flips.h>

#include <algorithm>
#include <vector>

namespace intact
{
  namespace
  {
    /// The vertices of s's star but s, ascending.
    std::vector<VertexId>
    link_vertices(TetMesh &mesh, const VertexId s)
    {
      std::vector<TetId> star;
      collect_vertex_star(mesh, s, star);
      std::vector<VertexId> link;
      for (const TetId t : star)
        for (const VertexId x : mesh.tet(t))
          if (x != s)
            link.push_back(x);
      std::sort(link.begin(), link.end());
      link.erase(std::unique(link.begin(), link.end()), link.end());
      return link;
    }

    /// Removes one edge s-x, x not in @p onto; false if none can go.
    bool
    remove_one_edge_at(TetMesh &mesh, const VertexId s, const std::span<const VertexId> onto,
                       const std::vector<std::array<Point3, 3>> *keep_clear)
    {
      std::vector<TetId> scratch;
      for (const VertexId x : link_vertices(mesh, s))
        if (std::find(onto.begin(), onto.end(), x) == onto.end())
          if (const TetId t = find_edge_tet(mesh, s, x, scratch, true);
              t != invalid_tet && remove_edge(mesh, t, local_edge(mesh.local_index(t, s), mesh.local_index(t, x)),
                                              -1.0, 16, false, QualityMeasure::gamma, nullptr, keep_clear)
                                      .status == FlipStatus::done)
            return true;
      return false;
    }
  } // namespace

  VertexRemoval
  remove_vertex_by_flips(TetMesh &mesh, const VertexId s, const std::span<const VertexId> onto,
                         const std::vector<std::array<Point3, 3>> *keep_clear, const unsigned int max_edge_removals)
  {
    VertexRemoval result;
    mesh.begin_journal();
    while (true)
      {
        if (const Collapse c = collapse_point(mesh, s, 0, 0, onto); c.done)
          {
            mesh.end_journal();
            result.done = true;
            result.onto = c.onto;
            return result;
          }
        if (result.edge_removals == max_edge_removals || !remove_one_edge_at(mesh, s, onto, keep_clear))
          break;
        ++result.edge_removals;
      }
    mesh.rollback();
    result.edge_removals = 0;
    return result;
  }
} // namespace intact
