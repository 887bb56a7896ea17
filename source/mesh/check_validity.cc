#include <intact/mesh/check_validity.h>

#include "geometry/exact_predicates.h"
#include "mesh/orient_replacing.h"

#include <algorithm>
#include <future>

namespace intact
{
  std::string
  ValidityReport::summary() const
  {
    std::string s = valid() ? "valid" : std::to_string(n_problems) + " problem(s)";
    s += ": " + std::to_string(n_real_tets) + " tets, " + std::to_string(n_ghost_tets) + " ghost tets, " +
         std::to_string(n_used_vertices) + " vertices";
    for (const std::string &p : problems)
      s += "\n  " + p;
    return s;
  }

  namespace
  {
    class Checker
    {
    public:
      Checker(const TetMesh &mesh, const ValidityOptions &options, ValidityReport &report)
        : mesh(mesh)
        , options(options)
        , report(report)
      {}

      void
      problem(const std::string &what)
      {
        ++report.n_problems;
        if (report.problems.size() < options.max_reported)
          report.problems.push_back(what);
      }

      /// The oriented face f of t, rotated so that its smallest id comes first.
      std::array<VertexId, 3>
      oriented_face(const TetId t, const unsigned int f) const
      {
        const auto &fv = tet_numbering::face_vertex[f];
        std::array<VertexId, 3> v{mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2])};
        std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
        return v;
      }

      void
      check_adjacency(const TetId t)
      {
        for (unsigned int f = 0; f < 4; ++f)
          {
            const FaceRef r = mesh.neighbor(t, f);
            // Built only for a problem: this runs for every face of the mesh.
            auto here = [&] { return "face " + std::to_string(f) + " of tet " + std::to_string(t); };
            if (r == invalid_face || tet_of(r) >= mesh.n_tet_slots())
              {
                problem(here() + " has no neighbour");
                continue;
              }
            if (mesh.is_deleted(tet_of(r)))
              {
                problem(here() + " borders deleted tet " + std::to_string(tet_of(r)));
                continue;
              }
            if (mesh.opposite(r) != make_face(t, f))
              {
                problem(here() + " is not reciprocated by tet " + std::to_string(tet_of(r)));
                continue;
              }
            // Seen from the other side the face has the opposite orientation.
            std::array<VertexId, 3> a = oriented_face(t, f), b = oriented_face(tet_of(r), face_of(r));
            std::swap(b[1], b[2]);
            if (a != b)
              problem(here() + " and face " + std::to_string(face_of(r)) + " of tet " + std::to_string(tet_of(r)) +
                      " do not match in vertices and orientation");
          }
      }

      void
      check_tet(const TetId t)
      {
        const std::array<VertexId, 4> v = mesh.tet(t);
        const auto n_inf = std::count(v.begin(), v.end(), infinite_vertex);
        for (const VertexId x : v)
          if (x != infinite_vertex && x >= mesh.n_vertices())
            problem("tet " + std::to_string(t) + " names vertex " + std::to_string(x) + " out of range");
        if (n_inf > 1)
          problem("tet " + std::to_string(t) + " has " + std::to_string(n_inf) + " infinite vertices");
        if (n_inf == 0)
          {
            ++report.n_real_tets;
            const int o =
              exact::orient3d(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]));
            if (o <= 0)
              problem("tet " + std::to_string(t) + (o == 0 ? " is flat" : " is inverted"));
          }
        else
          ++report.n_ghost_tets;
        for (const VertexId x : v)
          if (x != infinite_vertex && x < mesh.n_vertices() && mesh.vertex_tet(x) == invalid_tet)
            problem("vertex " + std::to_string(x) + " of tet " + std::to_string(t) + " has no incident tet");
        check_adjacency(t);
      }

      void
      check_vertices()
      {
        for (VertexId x = 0; x < mesh.n_vertices(); ++x)
          {
            const TetId t = mesh.vertex_tet(x);
            if (t == invalid_tet)
              continue;
            ++report.n_used_vertices;
            if (t >= mesh.n_tet_slots() || mesh.is_deleted(t))
              problem("vertex " + std::to_string(x) + " points to a dead tet " + std::to_string(t));
            else
              {
                const auto v = mesh.tet(t);
                if (std::find(v.begin(), v.end(), x) == v.end())
                  problem("vertex " + std::to_string(x) + " points to tet " + std::to_string(t) +
                          " that does not contain it");
              }
          }
      }

      /// Across face f of real tet t: the opposite vertex of the neighbour.
      void
      check_delaunay_face(const TetId t, const unsigned int f)
      {
        const FaceRef r = mesh.neighbor(t, f);
        const TetId u = tet_of(r);
        if (mesh.is_ghost(u))
          return;
        const VertexId w = mesh.vertex(u, face_of(r));
        const auto v = mesh.tet(t);
        if (exact::insphere_perturbed(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]),
                                      mesh.point(w)) > 0)
          problem("tet " + std::to_string(t) + " is not Delaunay: vertex " + std::to_string(w) +
                  " of neighbour " + std::to_string(u) + " is inside its circumsphere");
      }

      /**
       * A hull edge is convex when, for the ghost g on hull face F and the
       * ghost across an edge of F, the far vertex of that neighbour's face is
       * not beyond F.
       */
      void
      check_hull_face(const TetId g)
      {
        unsigned int k = 0;
        while (mesh.vertex(g, k) != infinite_vertex)
          ++k;
        for (unsigned int f = 0; f < 4; ++f)
          {
            if (f == k)
              continue;
            const FaceRef r = mesh.neighbor(g, f);
            const VertexId w = mesh.vertex(tet_of(r), face_of(r));
            if (w == infinite_vertex)
              continue; // reported by the adjacency check
            if (internal::orient_replacing(mesh, g, k, mesh.point(w)) > 0)
              problem("hull is not convex at ghost tet " + std::to_string(g) + ": vertex " + std::to_string(w) +
                      " lies beyond its hull face");
          }
      }

      /// The structural checks of the tets in slots [first, last).
      void
      check_structure(const TetId first, const TetId last)
      {
        for (TetId t = first; t < last; ++t)
          if (!mesh.is_deleted(t))
            check_tet(t);
      }

      /// The optional geometric checks of the tets in slots [first, last).
      void
      check_geometry(const TetId first, const TetId last)
      {
        for (TetId t = first; t < last; ++t)
          {
            if (mesh.is_deleted(t))
              continue;
            const bool ghost = mesh.is_ghost(t);
            if (options.delaunay && !ghost)
              for (unsigned int f = 0; f < 4; ++f)
                check_delaunay_face(t, f);
            if (options.convex_hull && ghost)
              check_hull_face(t);
          }
      }

    private:
      const TetMesh &mesh;
      const ValidityOptions &options;
      ValidityReport &report;
    };
  } // namespace

  namespace
  {
    /// Appends @p more to @p report: its problems after those already there, within max_reported.
    void
    append(ValidityReport &report, const ValidityReport &more, const std::size_t max_reported)
    {
      report.n_problems += more.n_problems;
      for (const std::string &p : more.problems)
        if (report.problems.size() < max_reported)
          report.problems.push_back(p);
      report.n_real_tets += more.n_real_tets;
      report.n_ghost_tets += more.n_ghost_tets;
      report.n_used_vertices += more.n_used_vertices;
    }

    /**
     * @p check on the slots [0, n) as one range, or as two halves, the
     * upper one on a second thread.  The check only reads the mesh, and
     * each half has its own report; the halves' problems are appended in
     * slot order, as one pass would list them.
     */
    template <typename Check>
    void
    over_slots(const TetMesh &mesh, const ValidityOptions &options, ValidityReport &report, const Check &check)
    {
      const TetId n = mesh.n_tet_slots();
      // Below this a thread costs more than the half it checks.
      constexpr TetId min_slots_to_split = 65536;
      if (options.threads < 2 || n < min_slots_to_split)
        {
          Checker checker(mesh, options, report);
          check(checker, TetId(0), n);
          return;
        }
      const TetId middle = n / 2;
      ValidityReport upper;
      auto other = std::async(std::launch::async, [&] {
        Checker checker(mesh, options, upper);
        check(checker, middle, n);
      });
      ValidityReport lower;
      {
        Checker checker(mesh, options, lower);
        check(checker, TetId(0), middle);
      }
      other.get();
      append(report, lower, options.max_reported);
      append(report, upper, options.max_reported);
    }
  } // namespace

  ValidityReport
  check_validity(const TetMesh &mesh, const ValidityOptions &options)
  {
    ValidityReport report;
    over_slots(mesh, options, report,
               [](Checker &checker, const TetId first, const TetId last) { checker.check_structure(first, last); });
    Checker(mesh, options, report).check_vertices();
    if (report.n_problems != 0 || !(options.delaunay || options.convex_hull))
      return report; // geometric checks assume a sound structure
    over_slots(mesh, options, report,
               [](Checker &checker, const TetId first, const TetId last) { checker.check_geometry(first, last); });
    return report;
  }
} // namespace intact
