#include <intact/geometry/quality.h>
#include <intact/optimization/poor_tet_cache.h>

#include "base/assert.h"
#include "optimization/tet_angle.h"

namespace intact
{
  PoorTetCache::PoorTetCache(const std::array<double, 2> &bounds)
    : bounds_(bounds)
  {
    for (unsigned int k = 0; k < 2; ++k)
      cosines_[k] = internal::cosine_of_degrees(bounds[k]);
  }

  void
  PoorTetCache::fit(const TetMesh &mesh)
  {
    if (state_.size() < mesh.n_tet_slots())
      {
        state_.resize(mesh.n_tet_slots(), 0);
        slot_cosine_.resize(mesh.n_tet_slots(), 0.0);
      }
  }

  double
  PoorTetCache::min_dihedral_cosine(const TetMesh &mesh, const TetId t)
  {
    fit(mesh);
    if (!(state_[t] & cosine_known))
      {
        slot_cosine_[t] = internal::tet_min_dihedral_cosine(mesh, t);
        state_[t] = std::uint8_t(state_[t] | cosine_known);
      }
    return slot_cosine_[t];
  }

  unsigned int
  PoorTetCache::index_of(const double bound) const
  {
    for (unsigned int k = 0; k < 2; ++k)
      if (bounds_[k] == bound)
        return k;
    return 2;
  }

  bool
  PoorTetCache::below(const TetMesh &mesh, const TetId t, const unsigned int k)
  {
    Assert(k < 2, dealii::ExcMessage("PoorTetCache holds two bounds"));
    fit(mesh);
    const auto known = [](unsigned int b) { return std::uint8_t(1u << (2 * b)); };
    const auto answer = [](unsigned int b) { return std::uint8_t(2u << (2 * b)); };
    if (!(state_[t] & known(k)))
      {
        // Both bounds at once: the steps ask both of nearly every tet.
        const VertexId *v = mesh.vertices(t);
        const auto below = has_dihedral_below(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]),
                                              cosines_);
        std::uint8_t s = std::uint8_t(state_[t] & cosine_known);
        for (unsigned int b = 0; b < 2; ++b)
          s = std::uint8_t(s | known(b) | (below[b] ? answer(b) : 0));
        state_[t] = s;
      }
    return (state_[t] & answer(k)) != 0;
  }
} // namespace intact
