/**
 * @file
 * Mesh optimisation (the paper's Step 8): quality flips and smoothing of
 * the free vertices, alternated, aimed at the worst dihedral angles.
 */
#pragma once

#include <intact/refinement/domain_mesh.h>

#include <cstddef>

namespace intact
{
  struct OptimizationOptions
  {
    /// Tets whose smallest dihedral angle is below this (degrees) are worked on.
    double dihedral_bound = 20.0;
    /// A point goes into a poor tet of four boundary vertices below
    /// dihedral_bound, but into one of three only below this (degrees): its
    /// free vertex can be smoothed instead, and the LPs of the insertions
    /// tried on such tets were the optimisation's largest cost (hammer.obj:
    /// 25,960 tries, 6,196 insertions; doc/quality.md, session 13).
    double insertion_bound_free_vertex = 5.0;
    /// An interior point the recovery left (id in [n_fixed, n_recovered)) in
    /// a tet whose smallest dihedral angle stays below this (degrees) after
    /// smoothing may be removed (collapse_point()).
    double collapse_bound = 5.0;
    /// Points placed by refinement may be removed too; refine_mesh() turns
    /// this off when a size was asked for (the points are there for it).
    bool collapse_refinement_points = true;
    /// Rounds of (flips, insertion, smoothing, collapse); a round that
    /// changes nothing ends early.  Three since session 24: a fourth full
    /// round left less for the extra rounds and the last step to do, but
    /// not more than they do themselves on the corpus, and cost about 6% of
    /// the median time (doc/quality.md, session 24).
    unsigned int rounds = 3;
    /// Rounds past @c rounds, each only while the round before raised the
    /// mesh's worst dihedral angle, and each looking only at the vertices
    /// of tets below three times that angle (or dihedral_bound, if lower).
    /// On the corpus they raise the worst angle on 9 models (dragknob.off
    /// 5.1 to 8.7 degrees) for about 1.5% more time at the median, spent
    /// where they gain (doc/quality.md, session 20).
    unsigned int extra_rounds = 4;
    /// After the rounds, the worst tet made better one at a time, at most
    /// this many changes (raise_worst_tets()); 0 turns it off.
    std::size_t worst_tet_changes = 1000;
    /// A last sweep of 3-2 and 4-4 flips for the mean gamma (polish_by_flips()).
    bool polish = true;
    /**
     * After the polish, raise_worst_tets() and the polish again, up to this
     * many times, each time only while the step raised the worst angle by
     * 0.01 degrees or more.  The polish's flips change the stars of the
     * worst tets, and a free vertex that could not climb before often can
     * after them: on structured_plate.off (hard_cases.py) the worst angle
     * went from 15.3 to 18.5 degrees, on eight.off from 10.9 to 14.5
     * (doc/quality.md, session 23).  0 turns it off.
     */
    unsigned int worst_tet_passes = 3;
    /**
     * When the optimisation leaves no tet below dihedral_bound, it runs
     * again with the bound this many degrees above the mesh's worst angle,
     * and again while the bound stays at most raise_up_to.  A run is kept
     * only if it raises the worst angle (by 0.01 degrees or more) without
     * lowering the mean gamma; else it is undone and the runs end.  0 (the
     * default) turns it off: on the corpus it raised the worst angle of the
     * models already above 20 degrees (sphere.off 20.3 to 30.6) but took
     * the median time ratio to TetGen from 0.98-1.09 to 1.12-1.16, past the
     * target, so it is asked for (intact-mesh --raise-worst on).  On a box
     * whose faces are 3 x 3 grids the optimisation stops at 21 degrees
     * without it, 34 with it (TetGen: 35; doc/quality.md, session 22).
     */
    double raise_step = 0.0;
    double raise_up_to = 50.0;
  };

  struct OptimizationReport
  {
    std::size_t edge_removals = 0, flips_23 = 0, smoothed = 0, rounds = 0;
    /// Points put into poor tets of three or four boundary vertices (remove_by_insertion()).
    std::size_t inserted = 0;
    /// Free vertices removed by collapse_point() because no position helped them.
    std::size_t collapsed = 0;
    /// Free vertices moved into a grown cavity instead (relocate_in_cavity()).
    std::size_t relocated_in_cavity = 0;
    /// Vertices moved, flips, points put in and vertices moved to a larger
    /// cavity by raise_worst_tets().
    std::size_t worst_climbed = 0, worst_flipped = 0, worst_inserted = 0, worst_relocated = 0;
    /// Vertices moved after a neighbour by raise_worst_tets() (climb_after_neighbour()).
    std::size_t worst_climbed_after_neighbour = 0;
    /// Flips of the last sweep for the mean gamma (polish_by_flips()).
    std::size_t polish_flips = 0;
    /// Runs with a raised bound (OptimizationOptions::raise_step).
    std::size_t raised_stages = 0;
    /// The passes after the polish that raised the worst angle (OptimizationOptions::worst_tet_passes).
    std::size_t worst_tet_passes = 0;
    /// Wall seconds spent in each step over all rounds: flips, insertion,
    /// smoothing, collapse and relocation, and the last polish.  They show
    /// where a model's optimisation time goes (doc/quality.md).
    double seconds_flips = 0, seconds_insertion = 0, seconds_smoothing = 0, seconds_collapse = 0,
           seconds_worst = 0, seconds_polish = 0;
  };

  /**
   * Alternates improve_by_flips(), remove_by_insertion() on the tets below
   * the bound with four fixed vertices (below insertion_bound_free_vertex
   * with three), and smooth_vertex() on every free vertex (id >= n_fixed)
   * of a tet below the bound, in id order; a recovery point still in a tet
   * below collapse_bound then collapses onto a neighbour if that raises its
   * star's worst gamma-quality and leaves no sharper dihedral angle than
   * the star had.  After the rounds (and the extra ones, while the worst
   * angle rises), raise_worst_tets() works on the worst tet alone, then
   * polish_by_flips() on the mean gamma, both again while the worst angle
   * rises (worst_tet_passes); all of it again with a raised
   * bound while no tet is left below the bound (raise_step).  Every step
   * judges its change by the worst dihedral angle of what it replaces, so
   * the mesh's worst angle never falls (tests/test_corpus_optimization.cc).  The boundary is
   * untouched: input vertices never move and constrained faces are never
   * flipped.
   */
  OptimizationReport
  optimize_mesh(DomainMesh &domain, const OptimizationOptions &options = {});
} // namespace intact
