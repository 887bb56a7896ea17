/**
 * @file
 * The sharpest edge of a cavity of tets, and the star of an edge added to
 * a cavity: how the point insertions and cavity relocations of the
 * optimisation open a cavity where no cone over it can beat its worst tet.
 * Private to the library.
 */
#pragma once

#include <intact/geometry/quality.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/tet_mesh.h>

#include "optimization/tet_angle.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace intact::internal
{
  /// A boundary edge of a cavity and half its interior angle there: no
  /// cone from one point over the cavity's boundary does better there.
  struct SharpEdge
  {
    VertexId a = invalid_vertex, b = invalid_vertex;
    double bound = 180;
  };

  /**
   * sharpest_cavity_edge() and worst_min_dihedral() of a cavity that only
   * grows between calls (its earlier tets unchanged): each tet's angles are
   * computed once, where the loops that open a cavity edge star by edge
   * star recomputed all of them at every step (pinion.off: 8% of the run).
   * The answers are those of the two functions, bit for bit.
   */
  class CavityAngles
  {
  public:
    /// Takes in the tets of @p cavity after those of the last call.
    void
    update(const TetMesh &mesh, const std::vector<TetId> &cavity)
    {
      const std::size_t old_size = sums_.size();
      for (std::size_t i = n_tets_; i < cavity.size(); ++i)
        {
          const VertexId *v = mesh.vertices(cavity[i]);
          const auto angles = dihedral_angles(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]));
          for (unsigned int e = 0; e < 6; ++e)
            {
              // dihedral_angles() lists the edges in tet_numbering's order.
              const VertexId a = v[tet_numbering::edge_vertex[e][0]], b = v[tet_numbering::edge_vertex[e][1]];
              sums_.emplace_back((std::uint64_t(std::min(a, b)) << 32) | std::max(a, b), angles[e]);
            }
          largest_cosine_ = std::max(largest_cosine_, tet_min_dihedral_cosine(mesh, cavity[i]));
        }
      n_tets_ = cavity.size();
      // Sorted as one sort of all would sort them: the sums below add the
      // angles of an edge in the same order.
      std::sort(sums_.begin() + old_size, sums_.end());
      std::inplace_merge(sums_.begin(), sums_.begin() + old_size, sums_.end());
    }

    /// A boundary edge of the cavity and half its interior angle there.
    SharpEdge
    sharpest() const
    {
      // Per edge of the cavity's tets, the sum of their dihedral angles at
      // it: 360 degrees inside the cavity, its interior angle on its boundary.
      SharpEdge sharpest;
      for (std::size_t i = 0; i < sums_.size();)
        {
          double sum = 0;
          std::size_t j = i;
          for (; j < sums_.size() && sums_[j].first == sums_[i].first; ++j)
            sum += sums_[j].second;
          if (0.5 * sum < sharpest.bound)
            sharpest = {VertexId(sums_[i].first >> 32), VertexId(sums_[i].first & 0xFFFFFFFFu), 0.5 * sum};
          i = j;
        }
      return sharpest;
    }

    /// The smallest dihedral angle of the cavity's tets (worst_min_dihedral()).
    double
    worst_min_dihedral() const
    {
      return n_tets_ == 0 ? 180 : dihedral_degrees(largest_cosine_);
    }

  private:
    std::vector<std::pair<std::uint64_t, double>> sums_;
    std::size_t n_tets_ = 0;
    double largest_cosine_ = -1;
  };

  /// No cone from one point over the cavity's boundary does better than
  /// the bound of the edge this returns.
  inline SharpEdge
  sharpest_cavity_edge(const TetMesh &mesh, const std::vector<TetId> &cavity)
  {
    CavityAngles angles;
    angles.update(mesh, cavity);
    return angles.sharpest();
  }

  /// Adds to @p cavity the real tets around edge a-b that its tets reach
  /// across unconstrained faces through a-b; returns how many.
  inline std::size_t
  add_edge_star(const TetMesh &mesh, std::vector<TetId> &cavity, const VertexId a, const VertexId b)
  {
    std::size_t added = 0;
    for (std::size_t i = 0; i < cavity.size(); ++i) // the new tets are walked on too
      {
        const TetId t = cavity[i];
        if (!mesh.has_vertex(t, a) || !mesh.has_vertex(t, b))
          continue;
        for (unsigned int f = 0; f < 4; ++f)
          {
            const VertexId w = mesh.vertex(t, f);
            const TetId u = tet_of(mesh.neighbor(t, f));
            if (w == a || w == b || is_face_constrained(mesh, make_face(t, f)) || mesh.is_ghost(u) ||
                std::find(cavity.begin(), cavity.end(), u) != cavity.end())
              continue;
            cavity.push_back(u);
            ++added;
          }
      }
    return added;
  }
} // namespace intact::internal
