#include <intact/delaunay/insert_point.h>
#include <intact/delaunay/locate_point.h>

#include "delaunay/cavity.h"
#include "geometry/exact_predicates.h"
#include "mesh/orient_replacing.h"

#include "base/assert.h"

#include <algorithm>

namespace intact
{
  namespace
  {
    using internal::in_cavity;
    using internal::known_outside;

    /// The two local vertices other than f and g (f != g): the edge shared
    /// by faces f and g.
    constexpr unsigned int other_two[4][4][2] = {
      {{0, 0}, {2, 3}, {1, 3}, {1, 2}},
      {{2, 3}, {0, 0}, {0, 3}, {0, 2}},
      {{1, 3}, {0, 3}, {0, 0}, {0, 1}},
      {{1, 2}, {0, 2}, {0, 1}, {0, 0}},
    };

    /// in_conflict() for a ghost: is @p p beyond its hull face?  Out of
    /// line, so that the cavity search keeps only the real-tet test inline.
    [[gnu::noinline]] bool
    ghost_in_conflict(const TetMesh &mesh, const TetId t, const Point3 &p)
    {
      const VertexId *v = mesh.vertices(t);
      unsigned int k = 0;
      while (v[k] != infinite_vertex)
        ++k;
      const int o = internal::orient_replacing(mesh, t, k, p);
      if (o != 0)
        return o > 0;
      // p is in the plane of the hull face: it conflicts with the ghost
      // exactly when it conflicts with the real tet behind the face, whose
      // sphere cuts that plane in the face's circumcircle.
      const VertexId *w = mesh.vertices(tet_of(mesh.neighbor(t, k)));
      return exact::insphere_perturbed(mesh.point(w[0]), mesh.point(w[1]), mesh.point(w[2]), mesh.point(w[3]), p) >
             0;
    }

    /// Does the circumsphere (for a ghost: the outer half-space) of @p t contain @p p?
    inline bool
    in_conflict(const TetMesh &mesh, const TetId t, const Point3 &p, const double bound)
    {
      const VertexId *v = mesh.vertices(t);
      // One well-predicted branch for the common, real tet.
      if ((v[0] != infinite_vertex) & (v[1] != infinite_vertex) & (v[2] != infinite_vertex) &
          (v[3] != infinite_vertex))
        return exact::insphere_perturbed(bound, mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]),
                                         mesh.point(v[3]), p) > 0;
      return ghost_in_conflict(mesh, t, p);
    }

    /// Prefetches the records of the neighbours of @p t: the cavity search
    /// visits them soon, and they are often far in memory.
    inline void
    prefetch_neighbors(const TetMesh &mesh, const TetId t)
    {
      const FaceRef *n = mesh.neighbors(t);
      for (unsigned int f = 0; f < 4; ++f)
        mesh.prefetch(tet_of(n[f]));
    }

    /**
     * Breadth-first growth of the cavity from a tet in conflict.  The walk
     * is memory-bound (the tets around a point of a late BRIO round were
     * made long before), so the records of each cavity tet's neighbours
     * are prefetched when it joins the cavity.
     */
    void
    find_cavity(TetMesh &mesh, const VertexId v, const TetId seed, InsertWorkspace &ws)
    {
      const Point3 &p = mesh.point(v);
      ws.cavity.clear();
      ws.boundary.clear();
      ws.tested_outside.clear();
      ws.cavity.push_back(seed);
      mesh.set_flags(seed, mesh.flags(seed) | in_cavity);
      prefetch_neighbors(mesh, seed);
      for (std::size_t i = 0; i < ws.cavity.size(); ++i)
        {
          const TetId t = ws.cavity[i];
          // The apex of each neighbour across a face is the one point its
          // insphere test needs that t does not have: fetch the four at once.
          for (unsigned int f = 0; f < 4; ++f)
            {
              const FaceRef r = mesh.neighbor(t, f);
              const VertexId apex = mesh.vertex(tet_of(r), face_of(r));
              if (apex != infinite_vertex)
                __builtin_prefetch(&mesh.point(apex));
            }
          for (unsigned int f = 0; f < 4; ++f)
            {
              const FaceRef r = mesh.neighbor(t, f);
              const TetId u = tet_of(r);
              if (ws.respect_constraints && (mesh.flags(t) & (TetMesh::constrained_face_0 << f)))
                continue; // never cross a constraint; the shrink step rebuilds the boundary
              const std::uint16_t fl = mesh.flags(u);
              if (fl & in_cavity)
                continue;
              if (!(fl & known_outside))
                {
                  if (in_conflict(mesh, u, p, ws.insphere_bound))
                    {
                      mesh.set_flags(u, fl | in_cavity);
                      ws.cavity.push_back(u);
                      prefetch_neighbors(mesh, u);
                      continue;
                    }
                  mesh.set_flags(u, fl | known_outside);
                  ws.tested_outside.push_back(u);
                }
              internal::add_boundary_face(mesh, ws, t, f, v);
            }
        }
    }

    inline std::uint32_t
    edge_hash(const std::uint64_t key)
    {
      return static_cast<std::uint32_t>((key * 0x9E3779B97F4A7C15ull) >> 32);
    }

    /// Links the new tets to each other through the edge hash (large cavities).
    void
    link_new_tets_by_hash(TetMesh &mesh, InsertWorkspace &ws)
    {
      std::size_t size = 64;
      while (size < 4 * ws.new_tets.size())
        size *= 2;
      if (ws.edge_table.size() < size)
        ws.edge_table.assign(size, {0, 0, 0});
      if (++ws.stamp == 0)
        {
          for (auto &slot : ws.edge_table)
            slot.stamp = 0;
          ws.stamp = 1;
        }
      const std::uint32_t mask = static_cast<std::uint32_t>(size - 1);
      for (std::size_t i = 0; i < ws.new_tets.size(); ++i)
        {
          const TetId t = ws.new_tets[i];
          const auto &nv = ws.boundary[i].vertices;
          const unsigned int f = ws.boundary[i].face; // position of v
          for (unsigned int g = 0; g < 4; ++g)
            {
              if (g == f)
                continue;
              VertexId a = nv[other_two[f][g][0]], b = nv[other_two[f][g][1]];
              if (a > b)
                std::swap(a, b);
              const std::uint64_t key = (std::uint64_t(a) << 32) | b;
              std::uint32_t h = edge_hash(key) & mask;
              while (true)
                {
                  auto &slot = ws.edge_table[h];
                  if (slot.stamp != ws.stamp)
                    {
                      slot = {key, make_face(t, g), ws.stamp};
                      break;
                    }
                  if (slot.key == key)
                    {
                      mesh.link(slot.face, make_face(t, g));
                      slot.key = ~std::uint64_t(0); // matched: each edge has exactly two faces
                      break;
                    }
                  h = (h + 1) & mask;
                }
            }
        }
    }

    /**
     * For new tet face g (containing v, which sits at position f): the
     * positions (x, y) such that (v, x, y) is the face in the cyclic order
     * of tet_numbering::face_vertex[g].  The twin face in the neighbouring
     * new tet runs (v, y, x).
     */
    constexpr unsigned int half_edge[4][4][2] = {
      {{0, 0}, {2, 3}, {3, 1}, {1, 2}},
      {{3, 2}, {0, 0}, {0, 3}, {2, 0}},
      {{1, 3}, {3, 0}, {0, 0}, {0, 1}},
      {{2, 1}, {0, 2}, {1, 0}, {0, 0}},
    };

    /// The three local positions other than f.
    constexpr unsigned int other_three[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

    /**
     * Gives each cavity-boundary vertex a local number 1, 2, ... (the
     * infinite vertex included, through the extra last entry of
     * local_index), and for each new tet the table cells of its three
     * half-edges and of their twins; false if there are too many boundary
     * vertices for the dense table.
     *
     * Branch-free: whether a vertex is new is data, not control flow (it is
     * new about one time in five, at random, which a branch mispredicts).
     */
    bool
    number_boundary_vertices(const TetMesh &mesh, InsertWorkspace &ws)
    {
      constexpr unsigned int K = InsertWorkspace::max_local_vertices;
      const std::size_t n_new = ws.new_tets.size();
      if (3 * n_new + 1 >= 0xFFFF)
        return false; // local numbers must fit in 16 bits
      const VertexId n_vertices = static_cast<VertexId>(mesh.n_vertices());
      if (ws.local_index.size() < std::size_t(n_vertices) + 1)
        ws.local_index.assign(std::size_t(n_vertices) + n_vertices / 4 + 64, 0);
      ws.local_vertices.resize(3 * n_new + 1);
      ws.half_edge_cells.resize(n_new);
      std::uint16_t *local_index = ws.local_index.data();
      VertexId *local_vertices = ws.local_vertices.data();
      unsigned int n_local = 0;
      for (std::size_t i = 0; i < n_new; ++i)
        {
          const unsigned int f = ws.boundary[i].face;
          unsigned int number[4];
          for (const unsigned int j : other_three[f])
            {
              const VertexId x = std::min(ws.boundary[i].vertices[j], n_vertices); // infinity -> n_vertices
              const unsigned int old = local_index[x];
              const unsigned int is_new = old == 0;
              local_vertices[n_local] = x; // kept only if x is new
              n_local += is_new;
              number[j] = is_new ? n_local : old;
              local_index[x] = static_cast<std::uint16_t>(number[j]);
            }
          auto &cells = ws.half_edge_cells[i];
          for (unsigned int k = 0; k < 3; ++k)
            {
              const unsigned int g = other_three[f][k];
              const unsigned int a = number[half_edge[f][g][0]] % K, b = number[half_edge[f][g][1]] % K;
              cells[k] = static_cast<std::uint16_t>(a * K + b);
              cells[k + 3] = static_cast<std::uint16_t>(b * K + a);
            }
        }
      ws.local_vertices.resize(n_local);
      if (n_local < K)
        return true;
      for (const VertexId x : ws.local_vertices)
        local_index[x] = 0;
      return false;
    }

    /**
     * Links the new tets to each other across the edges of the cavity
     * boundary: two branch-free passes over a dense half-edge table (write
     * every half-edge, then read every twin).
     */
    void
    link_new_tets(TetMesh &mesh, InsertWorkspace &ws)
    {
      if (!number_boundary_vertices(mesh, ws))
        {
          link_new_tets_by_hash(mesh, ws);
          return;
        }
      constexpr unsigned int K = InsertWorkspace::max_local_vertices;
      ws.half_edges.resize(K * K);
      FaceRef *table = ws.half_edges.data();
      const std::size_t n_new = ws.new_tets.size();
      for (std::size_t i = 0; i < n_new; ++i)
        {
          const unsigned int f = ws.boundary[i].face;
          const auto &cells = ws.half_edge_cells[i];
          const FaceRef base = make_face(ws.new_tets[i], 0);
          for (unsigned int k = 0; k < 3; ++k)
            table[cells[k]] = base + other_three[f][k];
        }
      for (std::size_t i = 0; i < n_new; ++i)
        {
          const unsigned int f = ws.boundary[i].face;
          const auto &cells = ws.half_edge_cells[i];
          const FaceRef base = make_face(ws.new_tets[i], 0);
          for (unsigned int k = 0; k < 3; ++k)
            mesh.set_neighbor(base + other_three[f][k], table[cells[k + 3]]);
        }
      for (const VertexId x : ws.local_vertices)
        ws.local_index[x] = 0;
    }

    /// Replaces the cavity by the star of the new vertex (the boundary
    /// records already name it); returns a real new tet.
    TetId
    fill_cavity(TetMesh &mesh, InsertWorkspace &ws)
    {
      const std::size_t n_new = ws.boundary.size();
      ws.new_tets.resize(n_new);
      for (std::size_t i = 0; i < n_new; ++i)
        {
          const auto &nv = ws.boundary[i].vertices;
          TetId t;
          if (i < ws.cavity.size())
            {
              t = ws.cavity[i];
              mesh.set_vertices(t, nv);
            }
          else
            t = mesh.create_tet(nv[0], nv[1], nv[2], nv[3]);
          mesh.set_flags(t, ws.boundary[i].flags);
          ws.new_tets[i] = t;
          mesh.link(make_face(t, ws.boundary[i].face), ws.boundary[i].outside);
        }
      for (std::size_t i = n_new; i < ws.cavity.size(); ++i)
        mesh.delete_tet(ws.cavity[i]);
      for (const TetId u : ws.tested_outside)
        mesh.set_flags(u, mesh.flags(u) & ~known_outside);
      link_new_tets(mesh, ws);

      if (ws.maintain_vertex_tets)
        for (std::size_t i = 0; i < n_new; ++i)
          for (const VertexId x : ws.boundary[i].vertices)
            if (x != infinite_vertex)
              mesh.set_vertex_tet(x, ws.new_tets[i]);
      // The star of v always has a real tet (the located tet's replacement
      // or a tet on a visible hull face).
      for (std::size_t i = 0; i < n_new; ++i)
        if (!mesh.is_ghost(ws.new_tets[i]))
          return ws.new_tets[i];
      Assert(false, dealii::ExcInternalError());
      return ws.new_tets[0];
    }
  } // namespace

  InsertResult
  insert_point(TetMesh &mesh, const VertexId v, const TetId hint, InsertWorkspace &ws)
  {
    const Point3 &p = mesh.point(v);
    const auto &[lower, upper] = ws.filter_box;
    if ((ws.insphere_bound > 0 || ws.orient_bound > 0) &&
        !(p[0] >= lower[0] && p[1] >= lower[1] && p[2] >= lower[2] && p[0] <= upper[0] && p[1] <= upper[1] &&
          p[2] <= upper[2]))
      ws.insphere_bound = ws.orient_bound = 0; // the filters' bounds hold inside the box only
    const LocateResult where = locate_point(mesh, p, hint, ws.random_state, ws.orient_bound);
    if (where.kind == LocateResult::Kind::on_vertex)
      return {InsertResult::Status::duplicate, where.vertex, where.tet, 0, 0, where.steps};
    find_cavity(mesh, v, where.tet, ws);
    if (ws.respect_constraints && !internal::shrink_cavity_to_constraints(mesh, v, where.tet, ws))
      return {InsertResult::Status::rejected, invalid_vertex, where.tet, 0, 0, where.steps};
    const auto n_removed = static_cast<std::uint32_t>(ws.cavity.size());
    const auto n_created = static_cast<std::uint32_t>(ws.boundary.size());
    const TetId t = fill_cavity(mesh, ws);
    return {InsertResult::Status::inserted, invalid_vertex, t, n_removed, n_created, where.steps};
  }
} // namespace intact
