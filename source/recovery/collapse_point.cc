#include <intact/geometry/predicates.h>
#include <intact/geometry/quality.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/mesh/vertex_star.h>
#include <intact/recovery/collapse_point.h>
#include <intact/recovery/relink_cavity.h>
#include <intact/recovery/relocate_suppressed.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace intact
{
  namespace
  {
    /**
     * The small sets of this file (a cavity's tets, its boundary's
     * vertices and edges) as sorted vectors: they hold tens of elements,
     * and a std::set node per element cost more than the geometry (the
     * optimisation calls collapse_point() for thousands of vertices).
     * Sorted, they are visited in the order a std::set visits them.
     */
    template <typename T>
    void
    sort_unique(std::vector<T> &v)
    {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
    }

    template <typename T>
    bool
    contains(const std::vector<T> &sorted, const T &x)
    {
      return std::binary_search(sorted.begin(), sorted.end(), x);
    }

    /// The cavity's faces that look outside, as the tets outside see them
    /// would pair; as (cavity tet, face) to build cones on.
    std::vector<std::pair<TetId, unsigned int>>
    boundary_of(const TetMesh &mesh, const std::vector<TetId> &cavity)
    {
      std::vector<std::pair<TetId, unsigned int>> faces;
      for (const TetId t : cavity)
        for (unsigned int f = 0; f < 4; ++f)
          if (!contains(cavity, tet_of(mesh.neighbor(t, f))))
            faces.emplace_back(t, f);
      return faces;
    }

    /// Can the cavity go without harm: no ghost in it, no constrained face
    /// or edge inside it, no vertex but s inside it?
    bool
    removable(const TetMesh &mesh, const std::vector<TetId> &cavity, const VertexId s)
    {
      std::vector<VertexId> on_boundary;
      std::vector<std::pair<VertexId, VertexId>> boundary_edges;
      for (const auto &[t, f] : boundary_of(mesh, cavity))
        {
          const auto &fv = tet_numbering::face_vertex[f];
          for (unsigned int i = 0; i < 3; ++i)
            {
              const VertexId a = mesh.vertex(t, fv[i]), b = mesh.vertex(t, fv[(i + 1) % 3]);
              on_boundary.push_back(a);
              boundary_edges.push_back(std::minmax(a, b));
            }
        }
      sort_unique(on_boundary);
      sort_unique(boundary_edges);
      for (const TetId t : cavity)
        {
          if (mesh.is_ghost(t))
            return false;
          for (unsigned int f = 0; f < 4; ++f)
            if (contains(cavity, tet_of(mesh.neighbor(t, f))) && is_face_constrained(mesh, make_face(t, f)))
              return false;
          for (unsigned int e = 0; e < 6; ++e)
            if (is_edge_constrained(mesh, t, e) &&
                !contains(boundary_edges, std::pair<VertexId, VertexId>(std::minmax(
                                            mesh.vertex(t, tet_numbering::edge_vertex[e][0]),
                                            mesh.vertex(t, tet_numbering::edge_vertex[e][1])))))
              return false;
          for (const VertexId v : mesh.tet(t))
            if (v != s && !contains(on_boundary, v))
              return false;
        }
      return !contains(on_boundary, s);
    }

    /// The cone from w over the cavity's boundary faces that do not hold w,
    /// if every tet is strictly positive, it fills the cavity exactly, and
    /// its worst gamma-quality beats @p to_beat and is at least
    /// min_relocated_quality: a cone that cannot win is given up at its
    /// first tet that shows it, before the exact tests (collapse_point()
    /// judges every boundary vertex of the cavity, most of them losers).
    bool
    cone_from(TetMesh &mesh, const std::vector<TetId> &cavity,
              const std::vector<std::pair<TetId, unsigned int>> &boundary, const std::vector<FaceRef> &outside,
              const VertexId w, const double to_beat, std::vector<std::array<VertexId, 4>> &fresh, double &worst)
    {
      fresh.clear();
      worst = 1;
      const auto loses = [&] { return !(worst > to_beat) || !(worst >= min_relocated_quality); };
      std::vector<VertexId> joined;
      for (const auto &[t, f] : boundary)
        {
          const auto &fv = tet_numbering::face_vertex[f];
          const std::array<VertexId, 4> v{mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2]), w};
          if (v[0] == w || v[1] == w || v[2] == w)
            continue;
          const Point3 &a = mesh.point(v[0]), &b = mesh.point(v[1]), &c = mesh.point(v[2]), &d = mesh.point(w);
          worst = std::min(worst, gamma_quality(a, b, c, d));
          if (loses() || orient3d(a, b, c, d) <= 0)
            return false;
          fresh.push_back(v);
          joined.insert(joined.end(), v.begin(), v.begin() + 3);
        }
      if (loses()) // a cone of no tets
        return false;
      if (!cavity_pairs_up(mesh, fresh, outside))
        return false;
      // A new edge (w, x) must not exist already outside the cavity: w's
      // neighbours through tets outside it, unless a cavity tet has the edge too.
      std::vector<TetId> star;
      collect_vertex_star(mesh, w, star);
      std::vector<VertexId> inside, outside_neighbours;
      for (const TetId t : star)
        for (const VertexId x : mesh.tet(t))
          (contains(cavity, t) ? inside : outside_neighbours).push_back(x);
      sort_unique(inside);
      sort_unique(outside_neighbours);
      for (const VertexId x : joined)
        if (contains(outside_neighbours, x) && !contains(inside, x))
          return false;
      return true;
    }
  } // namespace

  Collapse
  collapse_point(TetMesh &mesh, const VertexId s, const unsigned int max_layers, const double min_quality_to_beat,
                 const std::span<const VertexId> onto)
  {
    Collapse result;
    result.min_quality = min_quality_to_beat;
    std::vector<TetId> cavity;
    collect_vertex_star(mesh, s, cavity);
    sort_unique(cavity);
    for (unsigned int layer = 0; layer <= max_layers; ++layer)
      {
        if (layer > 0) // one more layer, across faces that are not constraints
          {
            for (const auto &[t, f] : boundary_of(mesh, cavity))
              if (!is_face_constrained(mesh, make_face(t, f)))
                cavity.push_back(tet_of(mesh.neighbor(t, f)));
            sort_unique(cavity);
          }
        if (!removable(mesh, cavity, s))
          continue;
        const std::vector<TetId> &tets = cavity;
        std::vector<FaceRef> outside;
        std::vector<std::array<VertexId, 3>> faces;
        std::vector<std::array<VertexId, 2>> edges;
        record_cavity(mesh, tets, outside, faces, edges);
        const auto boundary = boundary_of(mesh, cavity);
        std::vector<VertexId> candidates;
        for (const auto &[t, f] : boundary)
          for (const unsigned int i : tet_numbering::face_vertex[f])
            if (onto.empty() || std::find(onto.begin(), onto.end(), mesh.vertex(t, i)) != onto.end())
              candidates.push_back(mesh.vertex(t, i));
        sort_unique(candidates);
        std::vector<std::array<VertexId, 4>> fresh, best;
        for (const VertexId w : candidates)
          {
            double worst = 0;
            // Not tets that are flat in floating point (see relocate_suppressed.h).
            if (cone_from(mesh, cavity, boundary, outside, w, result.min_quality, fresh, worst))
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
