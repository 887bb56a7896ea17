#include <intact/mesh/constraints.h>
#include <intact/base/exceptions.h>
#include <intact/delaunay/locate_point.h>
#include <intact/recovery/remove_exterior.h>

#include "base/assert.h"
#include "mesh/orient_replacing.h"

#include "recovery/facet_plane.h"

#include <algorithm>
#include <limits>

namespace intact
{
  namespace
  {
    /// Cell ids by flood fill across faces that are not constrained.
    std::vector<int>
    find_cells(const TetMesh &mesh, int &n_cells)
    {
      std::vector<int> cell(mesh.n_tet_slots(), -1);
      std::vector<TetId> stack;
      n_cells = 0;
      // Cell 0 is the exterior: flooded from the ghosts first.
      for (int pass = 0; pass < 2; ++pass)
        for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
          {
            if (mesh.is_deleted(t) || cell[t] >= 0 || (pass == 0 && !mesh.is_ghost(t)))
              continue;
            // Every ghost is in cell 0, also when the ghosts close several
            // separate shells and so are not connected to each other.
            const int c = pass == 0 ? 0 : n_cells++;
            if (pass == 0)
              n_cells = 1;
            cell[t] = c;
            stack.assign(1, t);
            while (!stack.empty())
              {
                const TetId u = stack.back();
                stack.pop_back();
                for (unsigned int f = 0; f < 4; ++f)
                  {
                    const TetId w = tet_of(mesh.neighbor(u, f));
                    if (cell[w] < 0 && !is_face_constrained(mesh, make_face(u, f)))
                      {
                        cell[w] = c;
                        stack.push_back(w);
                      }
                  }
              }
          }
      return cell;
    }

    /// The ghost on the far side of face f of real tet t: same face, reversed.
    std::array<VertexId, 4>
    ghost_on(const TetMesh &mesh, const TetId t, const unsigned int f)
    {
      const auto &fv = tet_numbering::face_vertex[f];
      return {mesh.vertex(t, fv[0]), mesh.vertex(t, fv[2]), mesh.vertex(t, fv[1]), infinite_vertex};
    }
    constexpr std::size_t no_partner = std::numeric_limits<std::size_t>::max();

    /// The finite edge of ghost face @p f (0..2) of ghost vertices @p g:
    /// the two finite vertices other than g[f].
    std::array<VertexId, 2>
    ghost_face_edge(const std::array<VertexId, 4> &g, const unsigned int f)
    {
      std::array<VertexId, 2> e{invalid_vertex, invalid_vertex};
      for (const unsigned int i : tet_numbering::face_vertex[f])
        if (g[i] != infinite_vertex)
          (e[0] == invalid_vertex ? e[0] : e[1]) = g[i];
      return e;
    }

    /**
     * The domain face next to domain face @p inner around its edge (a, b),
     * found by walking round the edge through the exterior tets (cell 0)
     * on the far side of @p inner, seen from the domain tet it reaches.
     * Purely combinatorial: the mesh is a triangulation before the exterior
     * goes, so the walk ends at the other side of the exterior wedge.
     */
    FaceRef
    next_domain_face_round_edge(const TetMesh &mesh, const std::vector<int> &cell, const FaceRef inner,
                                const VertexId a, const VertexId b)
    {
      FaceRef across = mesh.opposite(inner);
      for (;;)
        {
          const TetId x = tet_of(across);
          unsigned int exit = 0;
          while (exit == face_of(across) || mesh.vertex(x, exit) == a || mesh.vertex(x, exit) == b)
            ++exit;
          const FaceRef next = mesh.neighbor(x, exit);
          if (cell[tet_of(next)] > 0)
            return next;
          across = next;
        }
    }

    /**
     * Where more than two domain faces meet at an edge (two solids that
     * touch along it, as in CAD assemblies), the exterior reaches the edge
     * in several wedges, and each ghost face on the edge must be linked to
     * the ghost across its own wedge, not to any other.  Returns, for each
     * entry of @p boundary and each of its ghost's faces 0..2, the entry
     * whose ghost is its partner, or no_partner on edges of two domain
     * faces (paired by key afterwards).  Runs before the exterior goes.
     */
    std::vector<std::array<std::size_t, 3>>
    exterior_wedge_partners(const TetMesh &mesh, const std::vector<int> &cell,
                            const std::vector<std::pair<FaceRef, std::array<VertexId, 4>>> &boundary)
    {
      std::vector<std::array<std::size_t, 3>> partner(boundary.size(), {no_partner, no_partner, no_partner});
      std::vector<std::array<VertexId, 2>> edges;
      std::vector<std::uint64_t> keys;
      for (const auto &entry : boundary)
        for (unsigned int f = 0; f < 3; ++f)
          {
            edges.push_back(ghost_face_edge(entry.second, f));
            keys.push_back(make_edge_key(edges.back()[0], edges.back()[1]));
          }
      std::vector<std::uint64_t> sorted = keys;
      std::sort(sorted.begin(), sorted.end());
      for (std::size_t i = 0; i < boundary.size(); ++i)
        for (unsigned int f = 0; f < 3; ++f)
          {
            const auto range = std::equal_range(sorted.begin(), sorted.end(), keys[3 * i + f]);
            if (range.second - range.first <= 2)
              continue;
            const auto &e = edges[3 * i + f];
            const FaceRef next = next_domain_face_round_edge(mesh, cell, boundary[i].first, e[0], e[1]);
            // boundary is in increasing order of its inner faces.
            const auto it = std::lower_bound(boundary.begin(), boundary.end(), next,
                                             [](const auto &entry, FaceRef r) { return entry.first < r; });
            Assert(it != boundary.end() && it->first == next, dealii::ExcInternalError());
            const std::size_t j = static_cast<std::size_t>(it - boundary.begin());
            for (unsigned int g = 0; g < 3; ++g)
              if (keys[3 * j + g] == keys[3 * i + f])
                partner[i][f] = j;
          }
      return partner;
    }

    /**
     * Cells holding a hole point become exterior (cell 0).  Throws
     * HoleMarkerError for a hole point on the surface or outside the
     * domain (a point the user means to name a cell with, which names
     * none), and when the holes leave no cell to mesh: no retry of the
     * recovery can change either.
     */
    void
    merge_hole_cells(const TetMesh &mesh, const std::vector<Point3> &holes, std::vector<int> &cell,
                     unsigned int &n_holes)
    {
      const std::vector<int> original = cell;
      std::uint32_t random_state = 2463534242u;
      for (std::size_t h = 0; h < holes.size(); ++h)
        {
          TetId start = 0;
          while (start < mesh.n_tet_slots() && (mesh.is_deleted(start) || mesh.is_ghost(start)))
            ++start;
          const LocateResult where = locate_point(mesh, holes[h], start, random_state);
          bool on_constraint = where.kind == LocateResult::Kind::on_vertex;
          if (where.kind == LocateResult::Kind::inside)
            for (unsigned int f = 0; f < 4; ++f)
              on_constraint = on_constraint || (is_face_constrained(mesh, make_face(where.tet, f)) &&
                                                internal::orient_replacing(mesh, where.tet, f, holes[h]) == 0);
          if (on_constraint)
            throw HoleMarkerError(h, holes[h], "lies on the surface: it names no cell");
          if (where.kind != LocateResult::Kind::inside || original[where.tet] <= 0)
            throw HoleMarkerError(h, holes[h], "lies outside the meshed domain: it names no cell");
          const int c = cell[where.tet];
          if (c > 0)
            {
              ++n_holes;
              for (int &x : cell)
                x = x == c ? 0 : x;
            }
        }
      if (!holes.empty() && std::none_of(cell.begin(), cell.end(), [](const int x) { return x > 0; }))
        throw HoleMarkerError(holes.size() - 1, holes.back(), "and the hole points before it leave no cell to mesh");
    }

    /// number_regions() on the cells @p cell (0 or less: not in a region)
    /// of a flood fill: numbered 1.. in the order of their smallest slot,
    /// as find_cells() numbers them.
    unsigned int
    number_cells(const TetMesh &mesh, const BoundaryConstraints &bc, const SurfaceMesh &surface,
                 const std::vector<int> &cell, const int n_cells, std::vector<int> &tet_region)
    {
      // Order the inner cells by (smallest input triangle on the boundary,
      // side).  The side, two exact predicates, is asked only of the faces
      // on each cell's smallest triangle, found first.
      constexpr std::uint32_t no_triangle = std::numeric_limits<std::uint32_t>::max();
      std::vector<std::uint32_t> smallest(n_cells, no_triangle);
      std::vector<std::vector<FaceRef>> on_smallest(n_cells);
      for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
        if (!mesh.is_deleted(t) && cell[t] > 0)
          for (unsigned int f = 0; f < 4; ++f)
            if (is_face_constrained(mesh, make_face(t, f)))
              {
                const auto &fv = tet_numbering::face_vertex[f];
                const auto it =
                  bc.subfaces.find(make_face_key(mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2])));
                if (it == bc.subfaces.end() || it->second > smallest[cell[t]])
                  continue;
                if (it->second < smallest[cell[t]])
                  {
                    smallest[cell[t]] = it->second;
                    on_smallest[cell[t]].clear();
                  }
                on_smallest[cell[t]].push_back(make_face(t, f));
              }
      constexpr std::uint64_t none = std::numeric_limits<std::uint64_t>::max();
      std::vector<std::uint64_t> key(n_cells, none);
      for (int c = 1; c < n_cells; ++c)
        for (const FaceRef r : on_smallest[c])
          {
            const auto &tri = surface.triangles[smallest[c]];
            const internal::FacetPlane plane(surface.points[tri[0]], surface.points[tri[1]], surface.points[tri[2]]);
            const std::uint64_t k =
              2 * std::uint64_t(smallest[c]) + (plane.side3d(mesh.point(mesh.vertex(tet_of(r), face_of(r)))) > 0);
            key[c] = std::min(key[c], k);
          }
      std::vector<int> order;
      for (int c = 1; c < n_cells; ++c)
        order.push_back(c);
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
      std::vector<int> region_of_cell(n_cells, 0);
      for (std::size_t i = 0; i < order.size(); ++i)
        region_of_cell[order[i]] = static_cast<int>(i + 1);

      tet_region.assign(mesh.n_tet_slots(), 0);
      for (TetId t = 0; t < cell.size(); ++t)
        if (!mesh.is_deleted(t) && cell[t] > 0)
          tet_region[t] = region_of_cell[cell[t]];
      return static_cast<unsigned int>(order.size());
    }

    /**
     * The cells left when the exterior is gone, numbered as find_cells()
     * would number them again: the removal keeps the slots and the faces
     * of the cells it keeps and closes them with constrained faces, so
     * only the emptied cells (holes) drop out of the numbering and the
     * flood fill need not run twice.
     */
    int
    renumber_kept_cells(const TetMesh &mesh, std::vector<int> &cell, const int n_cells)
    {
      cell.resize(mesh.n_tet_slots(), 0); // the new ghosts' slots
      std::vector<int> kept(n_cells, 0);
      for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
        if (!mesh.is_deleted(t) && !mesh.is_ghost(t) && cell[t] > 0)
          kept[cell[t]] = 1;
        else
          cell[t] = 0;
      int n = 1;
      for (int c = 1; c < n_cells; ++c)
        kept[c] = kept[c] ? n++ : 0;
      for (int &c : cell)
        c = kept[c];
      return n;
    }
  } // namespace

  unsigned int
  number_regions(const TetMesh &mesh, const BoundaryConstraints &bc, const SurfaceMesh &surface,
                 std::vector<int> &tet_region)
  {
    int n_cells = 0;
    const std::vector<int> cell = find_cells(mesh, n_cells);
    return number_cells(mesh, bc, surface, cell, n_cells, tet_region);
  }

  RegionAssignment
  remove_exterior(TetMesh &mesh, const BoundaryConstraints &bc, const SurfaceMesh &surface,
                  std::vector<int> &tet_region, const std::vector<Point3> &holes)
  {
    RegionAssignment result;
    int n_cells = 0;
    std::vector<int> cell = find_cells(mesh, n_cells);
    // A cell holding a hole point joins the exterior (TetGen's hole points).
    merge_hole_cells(mesh, holes, cell, result.n_holes);

    // New ghosts on the faces between the domain and the exterior.
    struct GhostEdge
    {
      std::uint64_t key;
      FaceRef face;
    };
    std::vector<GhostEdge> ghost_edges;
    std::vector<std::pair<FaceRef, std::array<VertexId, 4>>> boundary;
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      if (!mesh.is_deleted(t) && cell[t] > 0)
        for (unsigned int f = 0; f < 4; ++f)
          if (cell[tet_of(mesh.neighbor(t, f))] == 0)
            boundary.emplace_back(make_face(t, f), ghost_on(mesh, t, f));
    // Only an input edge of more than two triangles can have more than two
    // domain faces round it: on other surfaces the search is skipped.
    bool shared_edges = false;
    for (std::uint32_t e = 0; e < bc.edges.size() && !shared_edges; ++e)
      shared_edges = bc.facets_of_edge(e).size() > 2;
    const std::vector<std::array<std::size_t, 3>> partner =
      shared_edges ? exterior_wedge_partners(mesh, cell, boundary)
                   : std::vector<std::array<std::size_t, 3>>(boundary.size(), {no_partner, no_partner, no_partner});
    std::vector<TetId> ghost_of(boundary.size(), invalid_tet);
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      if (!mesh.is_deleted(t) && cell[t] == 0)
        {
          mesh.delete_tet(t);
          ++result.n_removed_tets;
        }
    for (std::size_t i = 0; i < boundary.size(); ++i)
      {
        const auto &[inner, g] = boundary[i];
        const TetId ghost = mesh.create_tet(g[0], g[1], g[2], g[3]);
        ghost_of[i] = ghost;
        mesh.link(make_face(ghost, 3), inner);
        set_face_constrained(mesh, inner);
        // Constrained edges are marked on every tet around them.
        const TetId t = tet_of(inner);
        std::uint16_t flags = mesh.flags(ghost);
        for (unsigned int e = 0; e < 6; ++e)
          {
            const VertexId a = g[tet_numbering::edge_vertex[e][0]], b = g[tet_numbering::edge_vertex[e][1]];
            if (a == infinite_vertex || b == infinite_vertex)
              continue;
            if (is_edge_constrained(mesh, t, local_edge(mesh.local_index(t, a), mesh.local_index(t, b))))
              flags |= TetMesh::constrained_edge_0 << e;
          }
        mesh.set_flags(ghost, flags);
        for (unsigned int f = 0; f < 3; ++f)
          if (partner[i][f] == no_partner)
            {
              const auto e = ghost_face_edge(g, f);
              ghost_edges.push_back({make_edge_key(e[0], e[1]), make_face(ghost, f)});
            }
      }
    // Across the exterior wedges of the edges where solids touch.
    for (std::size_t i = 0; i < boundary.size(); ++i)
      for (unsigned int f = 0; f < 3; ++f)
        if (const std::size_t j = partner[i][f]; j != no_partner && i < j)
          {
            const auto e = ghost_face_edge(boundary[i].second, f);
            const unsigned int h = mesh.local_index(ghost_of[j], e[0]) ^ mesh.local_index(ghost_of[j], e[1]) ^ 3u;
            Assert(h < 3 && partner[j][h] == i, dealii::ExcInternalError());
            mesh.link(make_face(ghost_of[i], f), make_face(ghost_of[j], h));
          }
    std::sort(ghost_edges.begin(), ghost_edges.end(),
              [](const GhostEdge &a, const GhostEdge &b) { return a.key != b.key ? a.key < b.key : a.face < b.face; });
    for (std::size_t i = 0; i < ghost_edges.size(); i += 2)
      {
        if (i + 1 >= ghost_edges.size() || ghost_edges[i].key != ghost_edges[i + 1].key ||
            (i + 2 < ghost_edges.size() && ghost_edges[i + 2].key == ghost_edges[i].key))
          {
            const std::uint64_t k = ghost_edges[i].key;
            result.problem = "the outer boundary is not a closed manifold surface at edge " +
                             std::to_string(k >> 32) + "-" + std::to_string(k & 0xFFFFFFFFu);
            return result;
          }
        mesh.link(ghost_edges[i].face, ghost_edges[i + 1].face);
      }
    // Incident tets: vertices of deleted tets may have lost theirs.
    for (VertexId v = 0; v < mesh.n_vertices(); ++v)
      mesh.set_vertex_tet(v, invalid_tet);
    for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
      if (!mesh.is_deleted(t))
        for (unsigned int i = 0; i < 4; ++i)
          if (mesh.vertex(t, i) != infinite_vertex)
            mesh.set_vertex_tet(mesh.vertex(t, i), t);
    const int n_kept = renumber_kept_cells(mesh, cell, n_cells);
    result.n_regions = number_cells(mesh, bc, surface, cell, n_kept, tet_region);
    return result;
  }
} // namespace intact
