/**
 * @file
 * The outcome of a local flip (paper §2: 2-3, 3-2 and 4-4 swaps).
 *
 * A flip that cannot be done is an expected, local event during boundary
 * recovery: it is a value the caller handles quietly, never an exception
 * (HXT's "soft failures").
 */
#pragma once

namespace intact
{
  enum class FlipStatus
  {
    /// The flip was done; the mesh is valid.
    done,
    /// The new tets would not all be strictly positive (the union of the
    /// old tets is not convex in the required way).  Nothing changed.
    not_convex,
    /// A constrained face or edge would disappear.  Nothing changed.
    constrained,
    /// A ghost tet is involved (a hull operation).  Nothing changed.
    ghost,
    /// The configuration is not the one the flip needs (for instance an
    /// edge with other than three tets around it for a 3-2 flip).
    wrong_configuration,
  };
} // namespace intact
