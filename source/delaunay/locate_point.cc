#include <intact/base/exceptions.h>
#include <intact/delaunay/locate_point.h>

#include "mesh/orient_replacing.h"

#include "base/assert.h"

namespace intact
{
  using internal::orient_replacing;

  namespace
  {
    inline std::uint32_t
    next_random(std::uint32_t &state)
    {
      // xorshift32: a few cycles, and plenty for choosing one of four faces.
      state ^= state << 13;
      state ^= state >> 17;
      state ^= state << 5;
      return state;
    }

    /// If @p t is a ghost, the real tet across its hull face; else t.
    TetId
    real_tet_near(const TetMesh &mesh, const TetId t)
    {
      for (unsigned int k = 0; k < 4; ++k)
        if (mesh.vertex(t, k) == infinite_vertex)
          return tet_of(mesh.neighbor(t, k));
      return t;
    }

    LocateResult
    classify_in(const TetMesh &mesh, const Point3 &p, const TetId t, const std::uint32_t steps)
    {
      for (unsigned int i = 0; i < 4; ++i)
        if (mesh.point(mesh.vertex(t, i)) == p)
          return {LocateResult::Kind::on_vertex, t, mesh.vertex(t, i), steps};
      return {LocateResult::Kind::inside, t, invalid_vertex, steps};
    }

    /// The fallback of a walk that did not end: test every tet.
    LocateResult
    locate_by_scan(const TetMesh &mesh, const Point3 &p, const std::uint32_t steps)
    {
      for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
        {
          if (mesh.is_deleted(t))
            continue;
          if (mesh.is_ghost(t))
            {
              unsigned int k = 0;
              while (mesh.vertex(t, k) != infinite_vertex)
                ++k;
              if (orient_replacing(mesh, t, k, p) > 0)
                return {LocateResult::Kind::outside_hull, t, invalid_vertex, steps};
              continue;
            }
          bool inside = true;
          for (unsigned int f = 0; f < 4 && inside; ++f)
            inside = orient_replacing(mesh, t, f, p) >= 0;
          if (inside)
            return classify_in(mesh, p, t, steps);
        }
      throw Error("point location failed: no tet of the mesh contains " + to_string(p) +
                  " and no hull face sees it (the ghosts do not close a convex hull)");
    }
  } // namespace

  LocateResult
  locate_point(const TetMesh &mesh, const Point3 &p, const TetId start, std::uint32_t &random_state,
               const double orient_bound)
  {
    Assert(start < mesh.n_tet_slots() && !mesh.is_deleted(start), dealii::ExcMessage("dead start tet"));
    const std::uint32_t max_steps = 64 + 4 * static_cast<std::uint32_t>(mesh.n_tet_slots());
    TetId t = real_tet_near(mesh, start);
    FaceRef entered = invalid_face;
    for (std::uint32_t steps = 1; steps <= max_steps; ++steps)
      {
        if (mesh.is_ghost(t))
          return {LocateResult::Kind::outside_hull, t, invalid_vertex, steps};
        const unsigned int first = next_random(random_state) & 3u;
        bool moved = false;
        for (unsigned int i = 0; i < 4; ++i)
          {
            const unsigned int f = (first + i) & 3u;
            if (make_face(t, f) == entered)
              continue; // p is on the inner side of the face we came through
            if (orient_replacing(mesh, t, f, p, orient_bound) < 0)
              {
                entered = mesh.neighbor(t, f);
                t = tet_of(entered);
                moved = true;
                break;
              }
          }
        if (!moved)
          return classify_in(mesh, p, t, steps);
      }
    return locate_by_scan(mesh, p, max_steps);
  }
} // namespace intact
