#include <intact/geometry/predicates.h>
#include <intact/geometry/quality.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/mesh/vertex_star.h>
#include <intact/recovery/collapse_point.h>
#include <intact/recovery/relink_cavity.h>
#include <intact/recovery/relocate_suppressed.h>

#include <algorithm>
#include <set>

namespace intact
{
  namespace
  {
    /// The cavity's faces that look outside, as the tets outside see them
    /// would pair; as (cavity tet, face) to build cones on.
    std::vector<std::pair<TetId, unsigned int>>
    boundary_of(const TetMesh &mesh, const std::set<TetId> &cavity)
    {
      std::vector<std::pair<TetId, unsigned int>> faces;
      for (const TetId t : cavity)
        for (unsigned int f = 0; f < 4; ++f)
          if (!cavity.count(tet_of(mesh.neighbor(t, f))))
            faces.emplace_back(t, f);
      return faces;
    }

    /// Can the cavity go without harm: no ghost in it, no constrained face
    /// or edge inside it, no vertex but s inside it?
    bool
    removable(const TetMesh &mesh, const std::set<TetId> &cavity, const VertexId s)
    {
      std::set<VertexId> on_boundary;
      std::set<std::pair<VertexId, VertexId>> boundary_edges;
      for (const auto &[t, f] : boundary_of(mesh, cavity))
        {
          const auto &fv = tet_numbering::face_vertex[f];
          for (unsigned int i = 0; i < 3; ++i)
            {
              const VertexId a = mesh.vertex(t, fv[i]), b = mesh.vertex(t, fv[(i + 1) % 3]);
              on_boundary.insert(a);
              boundary_edges.insert(std::minmax(a, b));
            }
        }
      for (const TetId t : cavity)
        {
          if (mesh.is_ghost(t))
            return false;
          for (unsigned int f = 0; f < 4; ++f)
            if (cavity.count(tet_of(mesh.neighbor(t, f))) && is_face_constrained(mesh, make_face(t, f)))
              return false;
          for (unsigned int e = 0; e < 6; ++e)
            if (is_edge_constrained(mesh, t, e) &&
                !boundary_edges.count(std::minmax(mesh.vertex(t, tet_numbering::edge_vertex[e][0]),
                                                  mesh.vertex(t, tet_numbering::edge_vertex[e][1]))))
              return false;
          for (const VertexId v : mesh.tet(t))
            if (v != s && !on_boundary.count(v))
              return false;
        }
      return !on_boundary.count(s);
    }

    /// The cone from w over the cavity's boundary faces that do not hold w,
    /// if every tet is strictly positive and it fills the cavity exactly.
    bool
    cone_from(TetMesh &mesh, const std::set<TetId> &cavity, const std::vector<std::pair<TetId, unsigned int>> &boundary,
              const std::vector<FaceRef> &outside, const VertexId w, std::vector<std::array<VertexId, 4>> &fresh,
              double &worst)
    {
      fresh.clear();
      worst = 1;
      std::set<VertexId> joined;
      for (const auto &[t, f] : boundary)
        {
          const auto &fv = tet_numbering::face_vertex[f];
          const std::array<VertexId, 4> v{mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2]), w};
          if (v[0] == w || v[1] == w || v[2] == w)
            continue;
          const Point3 &a = mesh.point(v[0]), &b = mesh.point(v[1]), &c = mesh.point(v[2]), &d = mesh.point(w);
          if (orient3d(a, b, c, d) <= 0)
            return false;
          worst = std::min(worst, gamma_quality(a, b, c, d));
          fresh.push_back(v);
          joined.insert(v.begin(), v.begin() + 3);
        }
      if (!cavity_pairs_up(mesh, fresh, outside))
        return false;
      // A new edge (w, x) must not exist already outside the cavity: w's
      // neighbours through tets outside it, unless a cavity tet has the edge too.
      std::vector<TetId> star;
      collect_vertex_star(mesh, w, star);
      std::set<VertexId> inside, outside_neighbours;
      for (const TetId t : star)
        for (const VertexId x : mesh.tet(t))
          (cavity.count(t) ? inside : outside_neighbours).insert(x);
      for (const VertexId x : joined)
        if (outside_neighbours.count(x) && !inside.count(x))
          return false;
      return true;
    }
  } // namespace

  Collapse
  collapse_point(TetMesh &mesh, const VertexId s, const unsigned int max_layers, const double min_quality_to_beat)
  {
    Collapse result;
    result.min_quality = min_quality_to_beat;
    std::vector<TetId> star;
    collect_vertex_star(mesh, s, star);
    std::set<TetId> cavity(star.begin(), star.end());
    for (unsigned int layer = 0; layer <= max_layers; ++layer)
      {
        if (layer > 0) // one more layer, across faces that are not constraints
          for (const auto &[t, f] : boundary_of(mesh, cavity))
            if (!is_face_constrained(mesh, make_face(t, f)))
              cavity.insert(tet_of(mesh.neighbor(t, f)));
        if (!removable(mesh, cavity, s))
          continue;
        const std::vector<TetId> tets(cavity.begin(), cavity.end());
        std::vector<FaceRef> outside;
        std::vector<std::array<VertexId, 3>> faces;
        std::vector<std::array<VertexId, 2>> edges;
        record_cavity(mesh, tets, outside, faces, edges);
        const auto boundary = boundary_of(mesh, cavity);
        std::set<VertexId> candidates;
        for (const auto &[t, f] : boundary)
          for (const unsigned int i : tet_numbering::face_vertex[f])
            candidates.insert(mesh.vertex(t, i));
        std::vector<std::array<VertexId, 4>> fresh, best;
        for (const VertexId w : candidates)
          {
            double worst = 0;
            // Not tets that are flat in floating point (see relocate_suppressed.h).
            if (cone_from(mesh, cavity, boundary, outside, w, fresh, worst) && worst > result.min_quality &&
                worst >= min_relocated_quality)
              {
                result.done = true;
                result.onto = w;
                result.min_quality = worst;
                best = fresh;
              }
          }
        if (!result.done)
          continue;
        replace_cavity(mesh, tets, best, outside, faces, edges, false);
        mesh.set_vertex_tet(s, invalid_tet);
        return result;
      }
    return result;
  }
} // namespace intact
