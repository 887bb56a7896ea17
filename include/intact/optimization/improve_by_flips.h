/**
 * @file
 * Quality flips (the paper's Step 8): 2-3 flips and edge removals
 * (n -> 2n - 4, which includes 3-2 and 4-4) around poor tets, each done
 * only when it raises the worst dihedral angle of the tets it replaces.
 */
#pragma once

#include <intact/mesh/edge_ring.h>
#include <intact/mesh/tet_mesh.h>
#include <intact/optimization/poor_tet_cache.h>

#include <cstddef>
#include <vector>

namespace intact
{
  struct FlipImprovement
  {
    std::size_t edge_removals = 0, flips_23 = 0;
  };

  enum class TetFlip { none, edge_removal, flip_23 };

  /**
   * The flip improve_by_flips() makes for the poor tet @p t: the removal of
   * one of its unconstrained edges whose ring's best triangulation beats
   * the ring's worst dihedral angle, else the 2-3 flip of one of its
   * unconstrained faces whose three tets beat the two.  @p made, if given,
   * gets the new tets.  @p ring is scratch.
   */
  TetFlip
  improve_tet_by_flips(TetMesh &mesh, TetId t, EdgeRing &ring, PoorTetCache *cache = nullptr,
                       std::vector<TetId> *made = nullptr);

  /**
   * One sweep, in slot order, over the real tets whose smallest dihedral
   * angle is below @p dihedral_bound degrees.  For each: remove one of its
   * unconstrained edges if the best triangulation of the ring beats the
   * worst dihedral angle around the edge, else flip one of its
   * unconstrained faces 2-3 if the three new tets beat the two old ones.
   * Constrained faces and edges, and ghosts, are never touched, so the
   * boundary is kept exactly.
   *
   * With @p active, only the tets with a vertex v with (*active)[v] set
   * are looked at (optimize_mesh()'s worklist, MeshChanges).  With
   * @p cache, the poor tets are asked of it (if it holds @p dihedral_bound),
   * and it forgets the tets of every flip made.
   */
  FlipImprovement
  improve_by_flips(TetMesh &mesh, double dihedral_bound, const std::vector<char> *active = nullptr,
                   PoorTetCache *cache = nullptr);
} // namespace intact
