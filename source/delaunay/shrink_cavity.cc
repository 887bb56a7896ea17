#include <intact/mesh/constraints.h>
#include <intact/mesh/edge_ring.h>

#include "delaunay/cavity.h"
#include "mesh/orient_replacing.h"

#include <algorithm>

namespace intact::internal
{
  namespace
  {
    bool
    marked(const TetMesh &mesh, const TetId t)
    {
      return (mesh.flags(t) & in_cavity) != 0;
    }

    void
    unmark(TetMesh &mesh, const TetId t)
    {
      mesh.set_flags(t, mesh.flags(t) & ~in_cavity);
    }

    /// Would the tet made on face f of t (vertex f replaced by p) be flat or inverted?
    bool
    bad_new_tet(const TetMesh &mesh, const TetId t, const unsigned int f, const Point3 &p, const double bound)
    {
      const VertexId *v = mesh.vertices(t);
      for (unsigned int i = 0; i < 4; ++i)
        if (i != f && v[i] == infinite_vertex)
          return false; // the new tet is a ghost: nothing to check
      return orient_replacing(mesh, t, f, p, bound) <= 0;
    }

    /// Does the cavity swallow a constrained edge of t (every tet around it marked)?
    bool
    swallows_constrained_edge(const TetMesh &mesh, const TetId t)
    {
      for (unsigned int e = 0; e < 6; ++e)
        if (is_edge_constrained(mesh, t, e) &&
            walk_edge_ring(mesh, t, mesh.vertex(t, tet_numbering::edge_vertex[e][0]),
                           mesh.vertex(t, tet_numbering::edge_vertex[e][1]),
                           [&](const TetId u) { return marked(mesh, u); }))
          return true; // the walk stops at the first tet outside
      return false;
    }

    /**
     * The tets whose closure holds p: the located tet, and, when p lies on
     * one of its faces or edges, the tets across that face or around that
     * edge.  They must all stay in the cavity, or a new tet would be flat.
     */
    std::vector<TetId>
    tets_holding(const TetMesh &mesh, const TetId seed, const Point3 &p, const double bound)
    {
      std::vector<TetId> holding = {seed};
      std::vector<unsigned int> zero;
      for (unsigned int f = 0; f < 4 && !mesh.is_ghost(seed); ++f)
        if (orient_replacing(mesh, seed, f, p, bound) == 0)
          zero.push_back(f);
      if (zero.size() == 1)
        holding.push_back(tet_of(mesh.neighbor(seed, zero[0])));
      else if (zero.size() == 2)
        {
          // p is on the edge shared by the two faces: the edge opposite both.
          unsigned int ends[2], n = 0;
          for (unsigned int i = 0; i < 4; ++i)
            if (i != zero[0] && i != zero[1])
              ends[n++] = i;
          EdgeRing ring;
          collect_edge_ring(mesh, seed, local_edge(ends[0], ends[1]), ring, 1024, true, true);
          holding = ring.tets;
        }
      return holding;
    }

    /// For a tet that holds p, a constrained face to another cavity tet, or
    /// a swallowed constrained edge, is the other tets' problem: one of them
    /// leaves instead.
    bool
    must_leave(const TetMesh &mesh, const TetId t, const Point3 &p, const bool holds_point, const double bound)
    {
      for (unsigned int f = 0; f < 4; ++f)
        {
          const TetId u = tet_of(mesh.neighbor(t, f));
          if (marked(mesh, u) ? !holds_point && is_face_constrained(mesh, make_face(t, f))
                              : bad_new_tet(mesh, t, f, p, bound))
            return true;
        }
      return !holds_point && (mesh.flags(t) & TetMesh::constrained_edges) != 0 && swallows_constrained_edge(mesh, t);
    }

    /**
     * Keeps only the marked tets connected to the seed (through faces that
     * are not constraints), and lists them in breadth-first order.
     * Survivors are tagged with mark_b while the search runs: cavity tets
     * never carry it otherwise (it marks tets tested outside).
     */
    void
    keep_seed_component(TetMesh &mesh, const TetId seed, InsertWorkspace &ws)
    {
      for (const TetId t : ws.cavity)
        if (marked(mesh, t))
          mesh.set_flags(t, (mesh.flags(t) & ~in_cavity) | known_outside);
      ws.cavity.assign(1, seed);
      mesh.set_flags(seed, (mesh.flags(seed) & ~known_outside) | in_cavity);
      for (std::size_t i = 0; i < ws.cavity.size(); ++i)
        for (unsigned int f = 0; f < 4; ++f)
          {
            const TetId t = ws.cavity[i], u = tet_of(mesh.neighbor(t, f));
            if ((mesh.flags(u) & known_outside) && !is_face_constrained(mesh, make_face(t, f)))
              {
                mesh.set_flags(u, (mesh.flags(u) & ~known_outside) | in_cavity);
                ws.cavity.push_back(u);
              }
          }
    }

    /// A fresh round number for InsertWorkspace::on_boundary_round, sized
    /// to the mesh's vertices (they grow during a refinement).
    std::uint32_t
    next_boundary_round(const TetMesh &mesh, InsertWorkspace &ws)
    {
      if (ws.on_boundary_round.size() < mesh.n_vertices())
        ws.on_boundary_round.resize(mesh.n_vertices(), 0);
      if (++ws.boundary_round == 0) // wrapped: no stale round may match
        {
          std::fill(ws.on_boundary_round.begin(), ws.on_boundary_round.end(), 0);
          ws.boundary_round = 1;
        }
      return ws.boundary_round;
    }
  } // namespace

  bool
  shrink_cavity_to_constraints(TetMesh &mesh, const VertexId v, const TetId seed, InsertWorkspace &ws)
  {
    const Point3 &p = mesh.point(v);
    // The orientations are exact; the box filter (InsertWorkspace::orient_bound) only saves time.
    const std::vector<TetId> holding = tets_holding(mesh, seed, p, ws.orient_bound);
    auto holds = [&](TetId t) { return std::find(holding.begin(), holding.end(), t) != holding.end(); };
    // Tets tested outside lose their mark now: the survivor search below
    // borrows it.
    for (const TetId u : ws.tested_outside)
      mesh.set_flags(u, mesh.flags(u) & ~known_outside);
    ws.tested_outside.clear();
    auto give_up = [&]() {
      for (const TetId u : ws.cavity)
        unmark(mesh, u);
      ws.cavity.clear();
      ws.boundary.clear();
      return false;
    };
    for (const TetId t : holding)
      if (!marked(mesh, t))
        return give_up(); // p is on a constrained face or edge: that constraint must be split first
    // After recovery flips the mesh is no longer Delaunay, and a cavity of
    // tets "in conflict" may then enclose a vertex: it would vanish from
    // the mesh.  A tet at such a vertex leaves, and the shrinking resumes.
    for (bool swallowed = true; swallowed;)
      {
        for (bool changed = true; changed;)
          {
            changed = false;
            for (const TetId t : ws.cavity)
              if (marked(mesh, t) && must_leave(mesh, t, p, holds(t), ws.orient_bound))
                {
                  if (holds(t))
                    return give_up();
                  unmark(mesh, t);
                  changed = true;
                }
            if (changed)
              {
                const std::vector<TetId> before = ws.cavity;
                keep_seed_component(mesh, seed, ws);
                for (const TetId t : before) // survivors the search did not reach
                  mesh.set_flags(t, mesh.flags(t) & ~known_outside);
              }
          }
        ws.boundary.clear();
        const std::uint32_t round = next_boundary_round(mesh, ws);
        bool infinite_on_boundary = false;
        for (const TetId t : ws.cavity)
          for (unsigned int f = 0; f < 4; ++f)
            if (!marked(mesh, tet_of(mesh.neighbor(t, f))))
              {
                add_boundary_face(mesh, ws, t, f, v);
                for (const unsigned int i : tet_numbering::face_vertex[f])
                  if (const VertexId w = mesh.vertex(t, i); w == infinite_vertex)
                    infinite_on_boundary = true;
                  else
                    ws.on_boundary_round[w] = round;
              }
        auto on_boundary = [&](const VertexId w) {
          return w == infinite_vertex ? infinite_on_boundary : ws.on_boundary_round[w] == round;
        };
        swallowed = false;
        for (const TetId t : ws.cavity)
          if (marked(mesh, t) && !holds(t))
            for (const VertexId w : mesh.tet(t))
              if (!on_boundary(w))
                {
                  unmark(mesh, t);
                  swallowed = true;
                  break;
                }
        if (swallowed)
          {
            for (const TetId t : ws.cavity)
              if (holds(t) && !marked(mesh, t))
                return give_up();
            const std::vector<TetId> before = ws.cavity;
            keep_seed_component(mesh, seed, ws);
            for (const TetId t : before)
              mesh.set_flags(t, mesh.flags(t) & ~known_outside);
          }
      }
    return true;
  }
} // namespace intact::internal
