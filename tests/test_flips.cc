/**
 * The 2-3 and 3-2 flips (paper §2): on hand-built bipyramids, and at random
 * across a Delaunay mesh, where every successful 2-3 flip is undone by a
 * 3-2 flip on the new edge and must give back the same tets.
 */
#define BOOST_TEST_MODULE flips
#include <intact/delaunay/delaunay_tetrahedralize.h>
#include <intact/geometry/predicates.h>
#include <intact/mesh/build_from_tets.h>
#include <intact/mesh/check_validity.h>
#include <intact/mesh/constraints.h>
#include <intact/recovery/flip_23.h>
#include <intact/recovery/flip_32.h>
#include <intact/recovery/remove_edge.h>
#include <intact/recovery/remove_edge_recursively.h>
#include <intact/recovery/recover_edge_by_flips.h>
#include <intact/recovery/recover_edge_by_volume_point.h>
#include <intact/recovery/remove_segment_point.h>
#include <intact/recovery/remove_vertex_by_flips.h>
#include <intact/recovery/split_edge.h>
#include <intact/geometry/projection.h>
#include <intact/mesh/vertex_star.h>
#include <intact/mesh/edge_ring.h>
#include <intact/mesh/find_simplex.h>

#include <boost/test/unit_test.hpp>

#include "test_support.h"

#include <algorithm>
#include <optional>
#include <random>
#include <set>

using namespace intact;

namespace
{
  std::vector<Point3>
  bipyramid(double apex_x)
  {
    return {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {apex_x, 1, 2}, {apex_x, 1, -2}};
  }

  /// The shared face of the two tets of a bipyramid.
  FaceRef
  shared_face(const TetMesh &mesh)
  {
    for (unsigned int f = 0; f < 4; ++f)
      if (!mesh.is_ghost(tet_of(mesh.neighbor(0, f))))
        return make_face(0, f);
    return invalid_face;
  }

  void
  require_valid(const TetMesh &mesh, bool convex_hull = true)
  {
    const ValidityReport r = check_validity(mesh, {.convex_hull = convex_hull});
    BOOST_TEST_INFO(r.summary());
    BOOST_REQUIRE(r.valid());
  }

  /// A 6 x 6 x 6 grid whose coordinates are moved by up to 0.05 (from @p g):
  /// rings that no single n -> 2n - 4 step can triangulate, but no
  /// cospherical points.
  std::vector<Point3>
  perturbed_grid(std::mt19937 &g)
  {
    std::vector<Point3> points = testing::grid_points(6, 6, 6);
    std::uniform_real_distribution<double> jitter(-0.05, 0.05);
    for (auto &p : points)
      for (double &x : p)
        x += jitter(g);
    return points;
  }

  /// The vertices of face @p f of @p t, sorted.
  std::array<VertexId, 3>
  sorted_face(const TetMesh &mesh, TetId t, unsigned int f)
  {
    const auto &fv = tet_numbering::face_vertex[f];
    std::array<VertexId, 3> v = {mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2])};
    std::sort(v.begin(), v.end());
    return v;
  }

  /// Local edge of @p t joining vertices a and b.
  unsigned int
  edge_of(const TetMesh &mesh, TetId t, VertexId a, VertexId b)
  {
    const auto v = mesh.tet(t);
    return local_edge(unsigned(std::find(v.begin(), v.end(), a) - v.begin()),
                      unsigned(std::find(v.begin(), v.end(), b) - v.begin()));
  }

  /// A random local edge of a random slot of @p mesh, if that slot is a
  /// real tet (the edge is drawn only then), and the edge's middle.
  struct RandomEdge
  {
    TetId tet;
    unsigned int edge;
    Point3 middle;
  };

  std::optional<RandomEdge>
  random_edge(const TetMesh &mesh, std::mt19937 &g)
  {
    const TetId t = std::uniform_int_distribution<TetId>(0, TetId(mesh.n_tet_slots() - 1))(g);
    if (mesh.is_deleted(t) || mesh.is_ghost(t))
      return std::nullopt;
    const unsigned int e = g() % 6;
    const Point3 &a = mesh.point(mesh.vertex(t, tet_numbering::edge_vertex[e][0]));
    const Point3 &b = mesh.point(mesh.vertex(t, tet_numbering::edge_vertex[e][1]));
    return RandomEdge{t, e, {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2}};
  }
} // namespace

BOOST_AUTO_TEST_CASE(bipyramid_23_and_back)
{
  TetMesh mesh = build_from_tets(bipyramid(1), {{0, 1, 2, 3}, {0, 1, 2, 4}});
  const auto before = testing::tets_by_coordinates(mesh);
  const Flip23Result r = flip_23(mesh, shared_face(mesh));
  BOOST_REQUIRE((r.status == FlipStatus::done));
  require_valid(mesh);
  BOOST_TEST(mesh.n_real_tets() == 3u);
  // Each new tet has the edge 3-4.
  for (const TetId t : r.tets)
    {
      const auto v = mesh.tet(t);
      BOOST_TEST(std::count(v.begin(), v.end(), 3u) == 1);
      BOOST_TEST(std::count(v.begin(), v.end(), 4u) == 1);
    }
  const Flip32Result back = flip_32(mesh, r.tets[0], edge_of(mesh, r.tets[0], 3, 4));
  BOOST_REQUIRE((back.status == FlipStatus::done));
  require_valid(mesh);
  BOOST_TEST((testing::tets_by_coordinates(mesh) == before));
}

BOOST_AUTO_TEST_CASE(refusals_change_nothing)
{
  // The apexes' edge misses the shared triangle: not convex.
  TetMesh mesh = build_from_tets(bipyramid(5), {{0, 1, 2, 3}, {0, 1, 2, 4}});
  const auto before = testing::tets_by_coordinates(mesh);
  BOOST_TEST((flip_23(mesh, shared_face(mesh)).status == FlipStatus::not_convex));
  BOOST_TEST((testing::tets_by_coordinates(mesh) == before));
  require_valid(mesh, false); // the union of the two tets is not convex

  // A constrained face is never removed.
  TetMesh constrained = build_from_tets(bipyramid(1), {{0, 1, 2, 3}, {0, 1, 2, 4}});
  set_face_constrained(constrained, shared_face(constrained));
  BOOST_TEST((flip_23(constrained, shared_face(constrained)).status == FlipStatus::constrained));
  BOOST_TEST(constrained.n_real_tets() == 2u);

  // Hull faces border ghosts.
  TetMesh hull = build_from_tets(bipyramid(1), {{0, 1, 2, 3}, {0, 1, 2, 4}});
  FaceRef ghost_face = invalid_face;
  for (unsigned int f = 0; f < 4; ++f)
    if (hull.is_ghost(tet_of(hull.neighbor(0, f))))
      ghost_face = make_face(0, f);
  BOOST_TEST((flip_23(hull, ghost_face).status == FlipStatus::ghost));
}

BOOST_AUTO_TEST_CASE(constraint_marks_survive_a_flip)
{
  TetMesh mesh = build_from_tets(bipyramid(1), {{0, 1, 2, 3}, {0, 1, 2, 4}});
  // Mark the outer face (0, 1, 3) of the upper tet.
  FaceRef outer = invalid_face;
  for (unsigned int f = 0; f < 4; ++f)
    if (mesh.vertex(0, f) == 2)
      outer = make_face(0, f);
  set_face_constrained(mesh, outer);
  BOOST_REQUIRE((flip_23(mesh, shared_face(mesh)).status == FlipStatus::done));
  require_valid(mesh);
  unsigned int marked_sides = 0;
  for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
    if (!mesh.is_deleted(t))
      for (unsigned int f = 0; f < 4; ++f)
        if (is_face_constrained(mesh, make_face(t, f)))
          {
            const auto &fv = tet_numbering::face_vertex[f];
            std::array<VertexId, 3> k{mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2])};
            std::sort(k.begin(), k.end());
            BOOST_TEST((k == std::array<VertexId, 3>{0, 1, 3}));
            ++marked_sides;
          }
  BOOST_TEST(marked_sides == 2u); // the real side and the ghost side
}

BOOST_AUTO_TEST_CASE(random_flips_and_their_inverses)
{
  DelaunayResult d = delaunay_tetrahedralize(testing::random_points(400, 99));
  TetMesh &mesh = d.mesh;
  std::mt19937 g(4);
  int done = 0, not_convex = 0, wrong = 0;
  for (int trial = 0; trial < 3000; ++trial)
    {
      const TetId t = std::uniform_int_distribution<TetId>(0, TetId(mesh.n_tet_slots() - 1))(g);
      if (mesh.is_deleted(t) || mesh.is_ghost(t))
        continue;
      const unsigned int f = g() % 4;
      const FaceRef face = make_face(t, f);
      if (mesh.is_ghost(tet_of(mesh.opposite(face))))
        continue;
      const VertexId apex0 = mesh.vertex(t, f), apex1 = mesh.vertex(tet_of(mesh.opposite(face)), face_of(mesh.opposite(face)));
      const auto before = testing::tets_by_coordinates(mesh);
      const Flip23Result r = flip_23(mesh, face);
      if (r.status == FlipStatus::not_convex)
        {
          ++not_convex;
          BOOST_REQUIRE((testing::tets_by_coordinates(mesh) == before));
          continue;
        }
      BOOST_REQUIRE((r.status == FlipStatus::done));
      ++done;
      require_valid(mesh);
      const Flip32Result back = flip_32(mesh, r.tets[1], edge_of(mesh, r.tets[1], apex0, apex1));
      BOOST_REQUIRE((back.status == FlipStatus::done));
      require_valid(mesh);
      BOOST_REQUIRE((testing::tets_by_coordinates(mesh) == before));
      // A 3-2 flip on an edge with more than three tets is refused.
      const TetId s = back.tets[0];
      for (unsigned int e = 0; e < 6; ++e)
        {
          const Flip32Result w = flip_32(mesh, s, e);
          if (w.status == FlipStatus::wrong_configuration)
            ++wrong;
          else if (w.status == FlipStatus::done)
            {
              require_valid(mesh);
              break; // the mesh changed; stop probing this tet
            }
        }
    }
  BOOST_TEST(done > 100);
  BOOST_TEST(not_convex > 100);
  BOOST_TEST(wrong > 100);
  require_valid(mesh);
}

BOOST_AUTO_TEST_CASE(flip_44_on_an_octahedron)
{
  // Four tets around the axis (+z, -z) of an octahedron; removing the axis
  // leaves four tets around a diagonal of the square.
  const std::vector<Point3> p = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  TetMesh mesh = build_from_tets(p, {{4, 5, 0, 1}, {4, 5, 1, 2}, {4, 5, 2, 3}, {4, 5, 3, 0}});
  const EdgeRemovalResult r = remove_edge(mesh, 0, edge_of(mesh, 0, 4, 5));
  BOOST_REQUIRE((r.status == FlipStatus::done));
  BOOST_TEST(r.n_removed == 4u);
  BOOST_TEST(r.tets.size() == 4u);
  require_valid(mesh);
  BOOST_TEST(mesh.n_real_tets() == 4u);
  for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
    if (!mesh.is_deleted(t) && !mesh.is_ghost(t))
      {
        const auto v = mesh.tet(t);
        BOOST_TEST(!(std::count(v.begin(), v.end(), 4u) && std::count(v.begin(), v.end(), 5u)));
      }
}

BOOST_AUTO_TEST_CASE(edge_removal_across_a_random_mesh)
{
  DelaunayResult d = delaunay_tetrahedralize(testing::random_points(300, 5));
  TetMesh &mesh = d.mesh;
  std::mt19937 g(8);
  std::array<int, 17> done_by_ring{};
  int refused = 0;
  for (int trial = 0; trial < 2000; ++trial)
    {
      const TetId t = std::uniform_int_distribution<TetId>(0, TetId(mesh.n_tet_slots() - 1))(g);
      if (mesh.is_deleted(t) || mesh.is_ghost(t))
        continue;
      const std::size_t before = mesh.n_real_tets();
      const EdgeRemovalResult r = remove_edge(mesh, t, g() % 6);
      if (r.status != FlipStatus::done)
        {
          ++refused;
          BOOST_REQUIRE(mesh.n_real_tets() == before);
          continue;
        }
      ++done_by_ring[r.n_removed];
      BOOST_REQUIRE(r.tets.size() == 2 * r.n_removed - 4);
      BOOST_REQUIRE(mesh.n_real_tets() == before + r.n_removed - 4);
      BOOST_REQUIRE(r.min_quality > 0);
      require_valid(mesh);
    }
  BOOST_TEST(done_by_ring[3] > 10);
  BOOST_TEST(done_by_ring[4] + done_by_ring[5] + done_by_ring[6] > 10);
  BOOST_TEST(refused > 10);
  BOOST_TEST(testing::euler_characteristic(mesh) == 1);
}

namespace
{
  /// Everything a rollback must give back: each slot's vertices,
  /// neighbours and flags, each vertex's tet, and the slot counts.
  struct MeshImage
  {
    std::vector<std::array<VertexId, 4>> vertices;
    std::vector<std::array<FaceRef, 4>> neighbors;
    std::vector<std::uint16_t> flags;
    std::vector<TetId> vertex_tets;
    std::size_t live = 0;

    explicit MeshImage(const TetMesh &mesh)
      : live(mesh.n_live_tets())
    {
      for (TetId t = 0; t < mesh.n_tet_slots(); ++t)
        {
          vertices.push_back(mesh.tet(t));
          neighbors.push_back({mesh.neighbor(t, 0), mesh.neighbor(t, 1), mesh.neighbor(t, 2), mesh.neighbor(t, 3)});
          flags.push_back(mesh.flags(t));
        }
      for (VertexId v = 0; v < mesh.n_vertices(); ++v)
        vertex_tets.push_back(mesh.vertex_tet(v));
    }
    bool
    operator==(const MeshImage &o) const
    {
      return vertices == o.vertices && neighbors == o.neighbors && flags == o.flags &&
             vertex_tets == o.vertex_tets && live == o.live;
    }
  };

  /// Up to @p n random flips (2-3 on faces, edge removal); how many were done.
  int
  random_flips(TetMesh &mesh, std::mt19937 &g, const int n)
  {
    int done = 0;
    for (int trial = 0; trial < n; ++trial)
      {
        const TetId t = std::uniform_int_distribution<TetId>(0, TetId(mesh.n_tet_slots() - 1))(g);
        if (mesh.is_deleted(t) || mesh.is_ghost(t))
          continue;
        const bool flipped = g() % 2 ? flip_23(mesh, make_face(t, g() % 4)).status == FlipStatus::done
                                     : remove_edge(mesh, t, g() % 6).status == FlipStatus::done;
        done += flipped;
      }
    return done;
  }
} // namespace

BOOST_AUTO_TEST_CASE(journal_rolls_flips_back_exactly)
{
  DelaunayResult d = delaunay_tetrahedralize(testing::random_points(200, 11));
  TetMesh &mesh = d.mesh;
  std::mt19937 g(3);
  // Some slots on the free list first, so that the flips reuse them.
  BOOST_REQUIRE(random_flips(mesh, g, 200) > 20);
  const MeshImage before(mesh);
  mesh.begin_journal();
  BOOST_REQUIRE(random_flips(mesh, g, 100) > 10);
  // A nested journal kept, and one rolled back, inside the outer one.
  mesh.begin_journal();
  BOOST_REQUIRE(random_flips(mesh, g, 100) > 10);
  mesh.end_journal();
  const MeshImage middle(mesh);
  mesh.begin_journal();
  BOOST_REQUIRE(random_flips(mesh, g, 100) > 10);
  BOOST_TEST(!(MeshImage(mesh) == middle));
  mesh.rollback();
  BOOST_TEST((MeshImage(mesh) == middle));
  require_valid(mesh);
  mesh.rollback();
  BOOST_TEST(!mesh.journaling());
  BOOST_TEST((MeshImage(mesh) == before));
  require_valid(mesh);
  // The free list is back too: the same slot comes next.
  TetMesh copy = mesh;
  BOOST_TEST(copy.create_tet(0, 1, 2, 3) == mesh.create_tet(0, 1, 2, 3));
  // Kept changes stay.
  mesh.delete_tet(TetId(mesh.n_tet_slots() - 1));
  mesh.begin_journal();
  BOOST_REQUIRE(random_flips(mesh, g, 100) > 10);
  const MeshImage kept(mesh);
  mesh.end_journal();
  BOOST_TEST((MeshImage(mesh) == kept));
}

// The trade the suppression's retry point makes when its journal grows
// (recover_boundary.cc, RetryPoint): a copy of a journaling mesh, rolled
// back, is the mesh as the journal began, while the original goes on.
BOOST_AUTO_TEST_CASE(a_rolled_back_copy_is_the_mesh_at_the_journal_start)
{
  DelaunayResult d = delaunay_tetrahedralize(testing::random_points(200, 13));
  TetMesh &mesh = d.mesh;
  std::mt19937 g(7);
  const MeshImage before(mesh);
  mesh.begin_journal();
  BOOST_TEST(mesh.journal_depth() == 1u);
  BOOST_REQUIRE(random_flips(mesh, g, 100) > 10);
  BOOST_TEST(mesh.journal_entries() > 0u);
  const MeshImage after(mesh);
  TetMesh start = mesh;
  start.rollback();
  start.release_journal_memory();
  BOOST_TEST(start.journal_entries() == 0u);
  BOOST_TEST((MeshImage(start) == before));
  require_valid(start);
  mesh.end_journal();
  mesh.release_journal_memory();
  BOOST_TEST(!mesh.journaling());
  BOOST_TEST((MeshImage(mesh) == after));
  // A retry from the copy: the mesh is the start again, and the copy can serve once more.
  mesh = start;
  BOOST_TEST((MeshImage(mesh) == before));
  BOOST_REQUIRE(random_flips(mesh, g, 100) > 10);
  mesh = start;
  BOOST_TEST((MeshImage(mesh) == before));
}

BOOST_AUTO_TEST_CASE(recursive_removal_takes_edges_that_one_removal_cannot)
{
  // A grid: cospherical points everywhere, so the mesh is full of rings
  // that one n -> 2n - 4 step cannot triangulate (as on CAD models).
  DelaunayResult d = delaunay_tetrahedralize(testing::grid_points(6, 6, 6));
  TetMesh &mesh = d.mesh;
  std::mt19937 g(5);
  int removed = 0, refused = 0;
  std::vector<TetId> scratch;
  for (int trial = 0; trial < 1500; ++trial)
    {
      const TetId t = std::uniform_int_distribution<TetId>(0, TetId(mesh.n_tet_slots() - 1))(g);
      if (mesh.is_deleted(t) || mesh.is_ghost(t))
        continue;
      const unsigned int e = g() % 6;
      const VertexId a = mesh.vertex(t, tet_numbering::edge_vertex[e][0]);
      const VertexId b = mesh.vertex(t, tet_numbering::edge_vertex[e][1]);
      if (remove_edge(mesh, t, e).status == FlipStatus::done)
        continue;
      const MeshImage before(mesh);
      mesh.begin_journal();
      RecursiveRemovalLimits limits;
      if (remove_edge_recursively(mesh, t, a, b, limits))
        {
          mesh.end_journal();
          ++removed;
          BOOST_REQUIRE(find_edge_tet(mesh, a, b, scratch) == invalid_tet);
          // More than the one flip that remove_edge() refused.
          BOOST_REQUIRE(limits.flip_budget <= RecursiveRemovalLimits{}.flip_budget - 2);
          require_valid(mesh);
        }
      else
        {
          mesh.rollback();
          ++refused;
          BOOST_REQUIRE((MeshImage(mesh) == before));
        }
    }
  BOOST_TEST_MESSAGE("removed " << removed << " refused " << refused);
  BOOST_TEST(removed > 10);
  BOOST_TEST(refused > 10);
  require_valid(mesh);
  BOOST_TEST(testing::euler_characteristic(mesh) == 1);
}

BOOST_AUTO_TEST_CASE(volume_points_recover_edges_that_flips_cannot)
{
  // Random segments across a perturbed grid: many are stuck for flips
  // (rings that no n -> 2n - 4 step can triangulate).  One interior point
  // near a stuck segment, then flips, recovers some; a failed try leaves
  // the mesh as it was, and a success keeps the segments recovered before.
  std::mt19937 g(7);
  const std::vector<Point3> points = perturbed_grid(g);
  DelaunayResult d = delaunay_tetrahedralize(points);
  TetMesh &mesh = d.mesh;
  InsertWorkspace workspace;
  std::vector<TetId> scratch;
  std::vector<std::array<VertexId, 2>> kept;
  int stuck = 0, recovered = 0;
  for (int trial = 0; trial < 400; ++trial)
    {
      const VertexId u = g() % points.size(), v = g() % points.size();
      if (u == v || find_edge_tet(mesh, u, v, scratch) != invalid_tet)
        continue;
      const EdgeRecovery flips = recover_edge_by_flips(mesh, u, v, 200);
      if (flips.status == EdgeRecovery::Status::recovered)
        {
          kept.push_back({u, v});
          continue;
        }
      if (flips.status != EdgeRecovery::Status::stuck)
        continue;
      ++stuck;
      const MeshImage before(mesh);
      const std::size_t n_vertices = mesh.n_vertices();
      const VolumePointRecovery r = recover_edge_by_volume_point(mesh, u, v, {}, workspace);
      if (!r.recovered)
        {
          BOOST_REQUIRE((MeshImage(mesh) == before));
          BOOST_REQUIRE(mesh.n_vertices() == n_vertices);
          continue;
        }
      ++recovered;
      BOOST_REQUIRE(r.tries >= 1u);
      BOOST_REQUIRE(mesh.n_vertices() == n_vertices + 1);
      BOOST_REQUIRE(r.point == n_vertices);
      BOOST_REQUIRE(find_edge_tet(mesh, u, v, scratch) != invalid_tet);
      require_valid(mesh);
      for (const auto &e : kept)
        BOOST_REQUIRE(find_edge_tet(mesh, e[0], e[1], scratch) != invalid_tet);
      kept.push_back({u, v});
    }
  BOOST_TEST_MESSAGE("stuck " << stuck << ", recovered by a volume point " << recovered);
  BOOST_TEST(stuck > 10);
  BOOST_TEST(recovered > 0);
  BOOST_TEST(recovered < stuck);
  require_valid(mesh);
}

BOOST_AUTO_TEST_CASE(edge_removal_keeps_a_segment_clear)
{
  // Random edges of a random mesh removed with a random segment to keep
  // clear: no face the removal makes may be one the segment passes
  // through, and some removals that would make one are refused.
  DelaunayResult d = delaunay_tetrahedralize(testing::random_points(300, 11));
  TetMesh &mesh = d.mesh;
  std::mt19937 g(12);
  int done = 0, refused_for_the_segment = 0;
  for (int trial = 0; trial < 3000; ++trial)
    {
      const auto drawn = random_edge(mesh, g);
      if (!drawn)
        continue;
      const auto [t, e, m] = *drawn;
      // A segment through the middle of the edge, so that it matters.
      std::uniform_real_distribution<double> offset(-0.3, 0.3);
      const Point3 o = {offset(g), offset(g), offset(g)};
      const std::array<Point3, 2> s = {Point3{m[0] + o[0], m[1] + o[1], m[2] + o[2]},
                                       Point3{m[0] - o[0], m[1] - o[1], m[2] - o[2]}};
      const MeshImage before(mesh);
      // The faces of the edge's star: the removal may keep those.
      EdgeRing ring;
      if (collect_edge_ring(mesh, t, e, ring) != EdgeRingStatus::complete)
        continue;
      std::set<std::array<VertexId, 3>> old_faces;
      for (const TetId x : ring.tets)
        for (unsigned int f = 0; f < 4; ++f)
          old_faces.insert(sorted_face(mesh, x, f));
      const EdgeRemovalResult r = remove_edge(mesh, t, e, -1.0, 16, false, QualityMeasure::gamma, &s);
      if (r.status != FlipStatus::done)
        {
          BOOST_REQUIRE((MeshImage(mesh) == before));
          mesh.begin_journal();
          refused_for_the_segment += remove_edge(mesh, t, e).status == FlipStatus::done;
          mesh.rollback();
          continue;
        }
      ++done;
      for (const TetId n : r.tets)
        for (unsigned int f = 0; f < 4; ++f)
          {
            const auto &fv = tet_numbering::face_vertex[f];
            if (old_faces.count(sorted_face(mesh, n, f)))
              continue;
            BOOST_REQUIRE(!segment_passes_through_triangle(s[0], s[1], mesh.point(mesh.vertex(n, fv[0])),
                                                           mesh.point(mesh.vertex(n, fv[1])),
                                                           mesh.point(mesh.vertex(n, fv[2]))));
          }
      require_valid(mesh);
    }
  BOOST_TEST_MESSAGE("done " << done << ", refused only for the segment " << refused_for_the_segment);
  BOOST_TEST(done > 10);
  BOOST_TEST(refused_for_the_segment > 10);
}

BOOST_AUTO_TEST_CASE(flip_eligibility_recovers_more_segments)
{
  // The same random segments across two copies of a perturbed grid, by
  // the paper's flips and by flips that never make a face the segment
  // passes through: the second recover more, and keep every segment
  // recovered before (they are marked constrained).
  std::mt19937 g(3);
  const std::vector<Point3> points = perturbed_grid(g);
  DelaunayResult paper = delaunay_tetrahedralize(points), eligible = delaunay_tetrahedralize(points);
  std::vector<TetId> scratch;
  int by_paper = 0, by_eligible = 0;
  std::vector<std::array<VertexId, 2>> kept;
  for (int trial = 0; trial < 300; ++trial)
    {
      const VertexId u = g() % points.size(), v = g() % points.size();
      if (u == v || find_edge_tet(paper.mesh, u, v, scratch) != invalid_tet ||
          find_edge_tet(eligible.mesh, u, v, scratch) != invalid_tet)
        continue;
      by_paper += recover_edge_by_flips(paper.mesh, u, v, 200, 0, false).status == EdgeRecovery::Status::recovered;
      if (recover_edge_by_flips(eligible.mesh, u, v, 200, 0, true).status == EdgeRecovery::Status::recovered)
        {
          ++by_eligible;
          kept.push_back({u, v});
        }
      for (const auto &e : kept)
        BOOST_REQUIRE(find_edge_tet(eligible.mesh, e[0], e[1], scratch) != invalid_tet);
    }
  BOOST_TEST_MESSAGE("recovered: paper's flips " << by_paper << ", eligible flips " << by_eligible);
  BOOST_TEST(by_eligible > by_paper);
  require_valid(paper.mesh);
  require_valid(eligible.mesh);
}

BOOST_AUTO_TEST_CASE(edge_removal_keeps_a_triangle_clear)
{
  // Random edges of a random mesh removed with a random triangle across
  // their middle to keep clear: no new edge may pass through it, and some
  // removals that would make one are refused.
  DelaunayResult d = delaunay_tetrahedralize(testing::random_points(300, 21));
  TetMesh &mesh = d.mesh;
  std::mt19937 g(22);
  int done = 0, refused_for_the_triangle = 0;
  for (int trial = 0; trial < 3000; ++trial)
    {
      const auto drawn = random_edge(mesh, g);
      if (!drawn)
        continue;
      const auto [t, e, m] = *drawn;
      std::uniform_real_distribution<double> offset(-0.3, 0.3);
      std::vector<std::array<Point3, 3>> clear(1);
      for (Point3 &c : clear[0])
        c = {m[0] + offset(g), m[1] + offset(g), m[2] + offset(g)};
      EdgeRing ring;
      if (collect_edge_ring(mesh, t, e, ring) != EdgeRingStatus::complete)
        continue;
      const MeshImage before(mesh);
      const EdgeRemovalResult r = remove_edge(mesh, t, e, -1.0, 16, false, QualityMeasure::gamma, nullptr, &clear);
      if (r.status != FlipStatus::done)
        {
          BOOST_REQUIRE((MeshImage(mesh) == before));
          mesh.begin_journal();
          refused_for_the_triangle += remove_edge(mesh, t, e).status == FlipStatus::done;
          mesh.rollback();
          continue;
        }
      ++done;
      // The new edges are the ring's diagonals.
      for (const TetId n : r.tets)
        for (unsigned int k = 0; k < 6; ++k)
          {
            const VertexId x = mesh.vertex(n, tet_numbering::edge_vertex[k][0]);
            const VertexId y = mesh.vertex(n, tet_numbering::edge_vertex[k][1]);
            if (x == ring.u || x == ring.v || y == ring.u || y == ring.v)
              continue;
            const auto ix = std::find(ring.ring.begin(), ring.ring.end(), x) - ring.ring.begin();
            const auto iy = std::find(ring.ring.begin(), ring.ring.end(), y) - ring.ring.begin();
            const auto gap = std::abs(ix - iy);
            if (gap == 1 || gap == static_cast<long>(ring.ring.size()) - 1)
              continue; // a side of the ring, there before
            BOOST_REQUIRE(!passes_through_any(clear, mesh.point(x), mesh.point(y)));
          }
      require_valid(mesh);
    }
  BOOST_TEST_MESSAGE("done " << done << ", refused only for the triangle " << refused_for_the_triangle);
  BOOST_TEST(done > 10);
  BOOST_TEST(refused_for_the_triangle > 10);
}

BOOST_AUTO_TEST_CASE(a_vertex_removed_by_flips_is_gone_or_the_mesh_is_as_it_was)
{
  // Random inner vertices of a random Delaunay mesh: each either leaves the
  // mesh (valid, no tet uses it) or nothing changes, bit for bit.  Some
  // need edge removals before the collapse, and a vertex given as the only
  // target is the one it goes onto.
  DelaunayResult d = delaunay_tetrahedralize(testing::random_points(400, 31));
  TetMesh &mesh = d.mesh;
  std::mt19937 g(32);
  int removed = 0, after_edge_removals = 0, kept = 0;
  std::vector<TetId> star;
  for (int trial = 0; trial < 300; ++trial)
    {
      const VertexId s = std::uniform_int_distribution<VertexId>(0, VertexId(mesh.n_vertices() - 1))(g);
      if (mesh.vertex_tet(s) == invalid_tet)
        continue;
      star.clear();
      collect_vertex_star(mesh, s, star);
      if (std::any_of(star.begin(), star.end(), [&](const TetId t) { return mesh.is_ghost(t); }))
        continue;
      // One of its neighbours, or any.
      const VertexId w = trial % 2 ? mesh.vertex(star.front(), (mesh.local_index(star.front(), s) + 1) % 4)
                                   : invalid_vertex;
      const std::vector<VertexId> onto = w == invalid_vertex ? std::vector<VertexId>{} : std::vector<VertexId>{w};
      const MeshImage before(mesh);
      const VertexRemoval r = remove_vertex_by_flips(mesh, s, onto, nullptr);
      if (!r.done)
        {
          BOOST_REQUIRE((MeshImage(mesh) == before));
          ++kept;
          continue;
        }
      ++removed;
      after_edge_removals += r.edge_removals > 0;
      BOOST_TEST(mesh.vertex_tet(s) == invalid_tet);
      for (TetId x = 0; x < mesh.n_tet_slots(); ++x)
        BOOST_REQUIRE((mesh.is_deleted(x) || !mesh.has_vertex(x, s)));
      if (w != invalid_vertex)
        BOOST_TEST(r.onto == w);
      require_valid(mesh);
    }
  BOOST_TEST_MESSAGE("removed " << removed << " (" << after_edge_removals << " after edge removals), kept " << kept);
  BOOST_TEST(removed > 20);
  BOOST_TEST(after_edge_removals > 0);
}

BOOST_AUTO_TEST_CASE(a_segment_point_goes_and_its_edge_comes_back_whole)
{
  // Inner edges of a random Delaunay mesh split at their middle into two
  // constrained subsegments, as Step 4 leaves them: remove_segment_point()
  // either gives the edge back whole and constrained, without the point,
  // or leaves the split mesh as it was.  A constrained face at the point
  // (a subface) keeps it.
  DelaunayResult d = delaunay_tetrahedralize(testing::random_points(400, 41));
  TetMesh &mesh = d.mesh;
  std::mt19937 g(42);
  std::vector<TetId> star;
  int whole = 0, kept = 0, kept_by_a_subface = 0;
  for (int trial = 0; trial < 400; ++trial)
    {
      const auto drawn = random_edge(mesh, g);
      if (!drawn)
        continue;
      const VertexId u = mesh.vertex(drawn->tet, tet_numbering::edge_vertex[drawn->edge][0]);
      const VertexId v = mesh.vertex(drawn->tet, tet_numbering::edge_vertex[drawn->edge][1]);
      const VertexId s = mesh.add_vertex(drawn->middle);
      if (!split_edge(mesh, u, v, s))
        continue;
      star.clear();
      collect_vertex_star(mesh, s, star);
      if (std::any_of(star.begin(), star.end(), [&](const TetId x) { return mesh.is_ghost(x); }))
        continue;
      BOOST_REQUIRE(mark_edge_constrained(mesh, u, s, star));
      BOOST_REQUIRE(mark_edge_constrained(mesh, s, v, star));
      const bool with_subface = trial % 5 == 0;
      if (with_subface)
        {
          star.clear();
          collect_vertex_star(mesh, s, star);
          set_face_constrained(mesh, make_face(star.front(), (mesh.local_index(star.front(), s) + 1) % 4));
        }
      const MeshImage before(mesh);
      VertexId added = invalid_vertex;
      if (!remove_segment_point(mesh, s, u, v, {}, nullptr, added))
        {
          BOOST_REQUIRE((MeshImage(mesh) == before));
          ++(with_subface ? kept_by_a_subface : kept);
          continue;
        }
      BOOST_REQUIRE(!with_subface);
      ++whole;
      BOOST_TEST(added == invalid_vertex);
      BOOST_TEST(mesh.vertex_tet(s) == invalid_tet);
      const TetId x = find_edge_tet(mesh, u, v, star);
      BOOST_REQUIRE(x != invalid_tet);
      BOOST_TEST(is_edge_constrained(mesh, x, edge_of(mesh, x, u, v)));
      require_valid(mesh);
    }
  BOOST_TEST_MESSAGE("whole again " << whole << ", kept " << kept << ", kept by a subface " << kept_by_a_subface);
  BOOST_TEST(whole > 20);
  BOOST_TEST(kept_by_a_subface > 5);
}
