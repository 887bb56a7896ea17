/**
 * @file
 * The answers of has_dihedral_below() for every tet slot, and its smallest
 * dihedral cosine, kept while the slot and its points stay as they are.
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <array>
#include <cstdint>
#include <vector>

namespace intact
{
  /**
   * Which tets have a dihedral angle below one of two bounds, remembered.
   *
   * Every step of a round of optimize_mesh() starts by looking for the
   * poor tets among those it has not seen unchanged: the flips, the
   * smoothing and the collapse each test the same tets again, and the test
   * was the largest single cost of boot.obj's optimisation (9% of the run,
   * session 15).  The answer depends only on the tet's four points, so it
   * holds until the slot is rewritten or one of its points moves; whoever
   * changes a slot calls forget() (optimize_mesh() does it for every slot
   * MeshChanges finds changed after a step, improve_by_flips() for the
   * tets of each flip it makes).  The answers are has_dihedral_below()'s
   * own, so a step sees exactly what it would have computed.
   */
  class PoorTetCache
  {
  public:
    /// Caches the tests against the angles @p bounds, in degrees (at most 90).
    explicit PoorTetCache(const std::array<double, 2> &bounds);

    /// Is a dihedral angle of real tet @p t below bound @p k (0 or 1)?
    bool
    below(const TetMesh &mesh, TetId t, unsigned int k);

    /// min_dihedral_cosine() of real tet @p t, remembered like the answers:
    /// the flips judge each edge ring by its worst tet, and the rings of
    /// one tet's six edges share most of their tets.
    double
    min_dihedral_cosine(const TetMesh &mesh, TetId t);

    /// The index of @p bound among the two, or 2 if it is neither.
    unsigned int
    index_of(double bound) const;

    /// Drops what is known of slot @p t.
    void
    forget(const TetId t)
    {
      if (t < state_.size())
        state_[t] = 0;
    }

  private:
    /// Sizes the arrays to the mesh's slots.
    void
    fit(const TetMesh &mesh);

    static constexpr std::uint8_t cosine_known = 16;
    std::array<double, 2> bounds_, cosines_;
    /// Per slot, for bound k: bit 2k set when known, bit 2k + 1 the answer;
    /// cosine_known when slot_cosine_ holds the slot's min_dihedral_cosine().
    std::vector<std::uint8_t> state_;
    std::vector<double> slot_cosine_;
  };
} // namespace intact
