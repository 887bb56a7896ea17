/**
 * @file
 * A last sweep of flips for the mean quality (paper Step 8, Table 2's
 * gamma column), after the sweeps that raise the worst dihedral angle.
 *
 * improve_by_flips() works only on tets below the dihedral bound and judges
 * by the worst angle alone.  Tets above the bound but of poor shape (gamma
 * up to 0.5: caps and wedges with no small angle) are left as they are, and
 * the mean gamma shows it (handle.off 0.383 against TetGen's 0.385).
 */
#pragma once

#include <intact/mesh/tet_mesh.h>

#include <cstddef>
#include <vector>

namespace intact
{
  /**
   * One sweep, in slot order, over the real tets of gamma-quality 0.5 or
   * less.  For each, an unconstrained edge whose ring has 3 or 4 tets is
   * removed (the 3-2 and 4-4 flips) when the new tets' worst gamma beats
   * the old ones', their mean gamma is not lower, and their worst dihedral
   * angle is not below the old ones' (so the worst angle that the earlier
   * sweeps reached never falls).  Constrained faces and edges, and ghosts,
   * are never touched.  With @p active, only the tets with a vertex v
   * with (*active)[v] set are looked at (MeshChanges: a sweep again after
   * a few changes, whose other tets would get the answers they got).
   * @return the number of flips made.
   */
  std::size_t
  polish_by_flips(TetMesh &mesh, const std::vector<char> *active = nullptr);
} // namespace intact
