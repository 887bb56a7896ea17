// The paper's edge configuration of Fig. 3 and facet configuration of Fig. 7
// with exact coordinates: the
// suppression orders and the locked points they leave (§3.1.2), then the
// relocation rounds (§4) that open every flat tet.
#define BOOST_TEST_MODULE steiner_suppression
#include <intact/geometry/predicates.h>
#include <intact/mesh/build_from_tets.h>
#include <intact/mesh/check_validity.h>
#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/recovery/equal_weight_point.h>
#include <intact/recovery/relocate_suppressed.h>
#include <intact/recovery/remove_exterior.h>
#include <intact/recovery/suppress_steiner_point.h>
#include <intact/recovery/suppression_order.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <map>

using namespace intact;

namespace
{
  /// Suppresses @p order one by one (each must succeed, with one copy: one
  /// region); returns the points of @p order locked afterwards, by id.
  std::vector<VertexId>
  suppress_in_order(TetMesh &mesh, BoundaryConstraints &bc, const SurfaceMesh &surface, std::vector<int> &regions,
                    const std::vector<VertexId> &order, FeasibleRegionSolver &solver)
  {
    for (const VertexId s : order)
      {
        const Suppression r = suppress_steiner_point(mesh, bc, surface, s, regions);
        BOOST_REQUIRE_MESSAGE(r.done, r.reason);
        BOOST_REQUIRE_EQUAL(r.points.size(), 1u);
      }
    std::vector<VertexId> locked;
    std::vector<TetId> scratch;
    std::vector<VertexId> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (const VertexId s : sorted)
      if (is_locked(mesh, s, solver, scratch))
        locked.push_back(s);
    return locked;
  }

  /// What the harnesses share: a semi-constrained mesh after boundary
  /// recovery with Steiner points, its exterior removed (one region).
  struct SemiConstrained
  {
    SurfaceMesh surface;
    TetMesh mesh;
    BoundaryConstraints bc;
    std::vector<int> regions;

    /// Marks @p edges constrained and removes the exterior.
    void
    finish(const std::vector<std::array<VertexId, 2>> &edges)
    {
      std::vector<TetId> scratch;
      for (const auto &e : edges)
        BOOST_REQUIRE(mark_edge_constrained(mesh, e[0], e[1], scratch));
      const RegionAssignment r = remove_exterior(mesh, bc, surface, regions);
      BOOST_REQUIRE(r.problem.empty());
      BOOST_REQUIRE_EQUAL(r.n_regions, 1u);
    }

    /// Suppresses in @p order; returns the points locked afterwards.
    std::vector<VertexId>
    suppress(const std::vector<VertexId> &order, FeasibleRegionSolver &solver)
    {
      return suppress_in_order(mesh, bc, surface, regions, order, solver);
    }

    /// Every input triangle is a constrained face again.
    void
    check_input_faces()
    {
      std::vector<TetId> scratch;
      for (const auto &t : surface.triangles)
        BOOST_TEST(is_face_constrained(mesh, find_face(mesh, t[0], t[1], t[2], scratch)));
    }

    /// Relocates @p order: every point ends inside and the mesh is valid.
    void
    relocate_all(const std::vector<VertexId> &order, FeasibleRegionSolver &solver)
    {
      BOOST_TEST(relocate_suppressed(mesh, bc, order, solver).remaining.empty());
      BOOST_TEST(check_validity(mesh).valid());
    }
  };

  /// Tet A B C D with edge AB split by S1, S2, S3 (exactly on it): the
  /// semi-constrained mesh of Fig. 3, boundary recovered with Steiner points.
  struct EdgeWithThreeSteinerPoints : SemiConstrained
  {
    static constexpr VertexId A = 0, B = 1, C = 2, D = 3, S1 = 4, S2 = 5, S3 = 6;

    EdgeWithThreeSteinerPoints()
    {
      surface.points = {{0, 0, 0}, {4, 0, 0}, {2, 3, -1}, {2, 3, 1}};
      surface.triangles = {{A, B, C}, {A, B, D}, {A, C, D}, {B, C, D}};
      std::vector<Point3> points = surface.points;
      points.insert(points.end(), {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
      const VertexId chain[5] = {A, S1, S2, S3, B};
      std::vector<std::array<VertexId, 4>> tets;
      for (unsigned int i = 0; i < 4; ++i)
        tets.push_back({chain[i], chain[i + 1], C, D});
      mesh = build_from_tets(points, tets);
      bc = BoundaryConstraints::from_surface(surface);
      const std::uint32_t ab = bc.edge_index(A, B);
      bc.set_chain(ab, std::vector<VertexId>(chain, chain + 5));
      for (const VertexId s : {S1, S2, S3})
        bc.add_steiner(s, SteinerKind::edge, ab);
      std::vector<TetId> scratch;
      auto constrain = [&](VertexId a, VertexId b, VertexId c, std::uint32_t facet) {
        set_face_constrained(mesh, find_face(mesh, a, b, c, scratch));
        bc.subfaces[make_face_key(a, b, c)] = facet;
      };
      for (unsigned int i = 0; i < 4; ++i)
        {
          constrain(chain[i], chain[i + 1], C, 0);
          constrain(chain[i], chain[i + 1], D, 1);
          BOOST_REQUIRE(mark_edge_constrained(mesh, chain[i], chain[i + 1], scratch));
        }
      constrain(A, C, D, 2);
      constrain(B, C, D, 3);
      finish({{A, C}, {A, D}, {B, C}, {B, D}, {C, D}});
    }
  };
} // namespace

BOOST_AUTO_TEST_CASE(paper_order_is_s1_s3_s2)
{
  std::mt19937 random(1);
  const std::vector<VertexId> chain = {0, 4, 5, 6, 1};
  BOOST_TEST(edge_suppression_order(chain, SteinerOrder::paper, random) == (std::vector<VertexId>{4, 6, 5}),
             boost::test_tools::per_element());
  const std::vector<VertexId> five = {0, 10, 11, 12, 13, 14, 1};
  BOOST_TEST(edge_suppression_order(five, SteinerOrder::paper, random) == (std::vector<VertexId>{10, 12, 14, 11, 13}),
             boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(paper_order_leaves_one_locked_point)
{
  EdgeWithThreeSteinerPoints m;
  FeasibleRegionSolver solver;
  const auto locked = m.suppress({m.S1, m.S3, m.S2}, solver);
  BOOST_TEST(locked == (std::vector<VertexId>{m.S2}), boost::test_tools::per_element());
  // The boundary is the input again: every input triangle a constrained face.
  std::vector<TetId> scratch;
  for (const auto &t : m.surface.triangles)
    BOOST_TEST(is_face_constrained(m.mesh, find_face(m.mesh, t[0], t[1], t[2], scratch)));
  BOOST_TEST(find_edge_tet(m.mesh, m.A, m.B, scratch) != invalid_tet);
  // Two rounds: S1 and S3 move first, then S2 (Fig. 4).
  const RelocationRounds r = relocate_suppressed(m.mesh, m.bc, {m.S1, m.S3, m.S2}, solver);
  BOOST_TEST(r.locked == 1u);
  BOOST_TEST(r.iterations == 2u);
  BOOST_TEST(r.remaining.empty());
  const ValidityReport v = check_validity(m.mesh);
  BOOST_TEST(v.valid(), v.summary());
  BOOST_TEST(m.bc.count(SteinerState::interior) == 3u);
}

BOOST_AUTO_TEST_CASE(four_of_six_orders_leave_two_locked_points)
{
  std::vector<VertexId> order = {4, 5, 6};
  unsigned int two_locked = 0, one_locked = 0;
  do
    {
      EdgeWithThreeSteinerPoints m;
      FeasibleRegionSolver solver;
      const std::size_t n = m.suppress(order, solver).size();
      two_locked += n == 2;
      one_locked += n == 1;
      // Every order ends with all three inside and every tet positive.
      const RelocationRounds r = relocate_suppressed(m.mesh, m.bc, order, solver);
      BOOST_TEST(r.remaining.empty());
      BOOST_TEST(r.iterations == n + 1);
      BOOST_TEST(check_validity(m.mesh).valid());
  } while (std::next_permutation(order.begin(), order.end()));
  BOOST_TEST(two_locked == 4u);
  BOOST_TEST(one_locked == 2u);
}

namespace
{
  /// Tet A B C D whose facet ABC (z = 0) holds Steiner points S1, S2, ...
  /// (vertices 4, 5, ...) on the given subfaces, each with apex D: a
  /// semi-constrained mesh after facet recovery.
  struct SubdividedFacet : SemiConstrained
  {
    std::vector<VertexId> steiner;
    static constexpr VertexId A = 0, B = 1, C = 2, D = 3;

    SubdividedFacet(const std::vector<Point3> &points_on_abc, const std::vector<std::array<VertexId, 3>> &subfaces)
    {
      surface.points = {{0, 0, 0}, {6, 0, 0}, {3, 6, 0}, {3, 2, 4}};
      surface.triangles = {{A, B, C}, {A, B, D}, {B, C, D}, {C, A, D}};
      std::vector<Point3> points = surface.points;
      points.insert(points.end(), points_on_abc.begin(), points_on_abc.end());
      std::vector<std::array<VertexId, 4>> tets;
      for (const auto &f : subfaces)
        {
          std::array<VertexId, 4> t{f[0], f[1], f[2], D};
          if (orient3d(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0)
            std::swap(t[0], t[1]);
          tets.push_back(t);
        }
      mesh = build_from_tets(points, tets);
      bc = BoundaryConstraints::from_surface(surface);
      for (VertexId s = 4; s < points.size(); ++s)
        {
          bc.add_steiner(s, SteinerKind::face, 0);
          bc.facet_steiner[0].push_back(s);
          steiner.push_back(s);
        }
      std::vector<TetId> scratch;
      auto constrain = [&](VertexId a, VertexId b, VertexId c, std::uint32_t facet) {
        set_face_constrained(mesh, find_face(mesh, a, b, c, scratch));
        bc.subfaces[make_face_key(a, b, c)] = facet;
      };
      for (const auto &f : subfaces)
        constrain(f[0], f[1], f[2], 0);
      constrain(A, B, D, 1);
      constrain(B, C, D, 2);
      constrain(C, A, D, 3);
      finish({{A, B}, {B, C}, {C, A}, {A, D}, {B, D}, {C, D}});
    }
  };

  constexpr VertexId S1 = 4, S2 = 5, S3 = 6, S4 = 7;

  /// The paper's Fig. 7a: S1 and S4 have 3 Steiner neighbours, S2 and S3
  /// have 2 (they share no subface).
  SubdividedFacet
  fig7()
  {
    constexpr VertexId A = 0, B = 1, C = 2;
    return SubdividedFacet({{3.2, 2, 0}, {3.6, 3.4, 0}, {2.2, 1.2, 0}, {2, 2.6, 0}},
                           {{A, B, S3}, {B, S1, S3}, {S1, S4, S3}, {S4, A, S3}, {B, C, S2}, {C, S4, S2}, {S4, S1, S2},
                            {S1, B, S2}, {C, A, S4}});
  }

  /// The paper's Fig. 8a (Case I): S1 S2 S3 span a subface, each has 2
  /// Steiner neighbours.
  SubdividedFacet
  case_one()
  {
    constexpr VertexId A = 0, B = 1, C = 2;
    return SubdividedFacet({{3.8, 2.4, 0}, {2.2, 2.4, 0}, {3, 1, 0}},
                           {{S1, S2, S3}, {A, S3, S2}, {B, S1, S3}, {C, S2, S1}, {S1, B, C}, {S2, C, A}, {S3, A, B}});
  }

  /// The paper's Fig. 9a (Case II): S1 inside triangle S2 S3 S4, each of
  /// the four with 3 Steiner neighbours.
  SubdividedFacet
  case_two()
  {
    constexpr VertexId A = 0, B = 1, C = 2;
    return SubdividedFacet({{3, 2.1, 0}, {2, 2.6, 0}, {3, 1, 0}, {4, 2.6, 0}},
                           {{S1, S2, S3}, {S1, S3, S4}, {S1, S4, S2}, {A, S3, S2}, {B, S4, S3}, {C, S2, S4}, {S4, B, C},
                            {S2, C, A}, {S3, A, B}});
  }
} // namespace

BOOST_AUTO_TEST_CASE(fig7_weights_and_the_weighted_order)
{
  SubdividedFacet m = fig7();
  std::vector<TetId> scratch;
  const unsigned int expected[4] = {3, 2, 2, 3};
  for (const VertexId s : {S1, S2, S3, S4})
    BOOST_TEST(steiner_weight(m.mesh, m.bc, 0, s, scratch) == expected[s - S1]);
  FeasibleRegionSolver solver;
  // Ascending weight, ties by id: S2, S3, S1, S4.
  // The paper (§3.2.2, Fig. 7b): the weighted order leaves 2 locked
  // points, S1 and S4.
  const auto locked = m.suppress({S2, S3, S1, S4}, solver);
  BOOST_TEST(locked == (std::vector<VertexId>{S1, S4}), boost::test_tools::per_element());
  m.check_input_faces();
  m.relocate_all({S2, S3, S1, S4}, solver);
}

BOOST_AUTO_TEST_CASE(fig7_all_24_orders)
{
  std::vector<VertexId> order = {4, 5, 6, 7};
  std::map<std::size_t, unsigned int> by_locked;
  do
    {
      SubdividedFacet m = fig7();
      FeasibleRegionSolver solver;
      ++by_locked[m.suppress(order, solver).size()];
      m.relocate_all(order, solver);
  } while (std::next_permutation(order.begin(), order.end()));
  for (const auto &[n, count] : by_locked)
    BOOST_TEST_MESSAGE(count << " of 24 orders leave " << n << " locked points");
  // The paper counts 20 of 24 orders with 3 locked points for its
  // suppression (Fig. 7c).  Ours re-triangulates each fan by exact ear
  // clipping and locks fewer: 8 orders leave 3, 15 leave 2 and one leaves
  // 1 (measured; a change here is a change of the suppression).  The
  // weighted order's 2 is still at or below 23 of the 24.
  BOOST_TEST(by_locked[3] == 8u);
  BOOST_TEST(by_locked[2] == 15u);
  BOOST_TEST(by_locked[1] == 1u);
}

BOOST_AUTO_TEST_CASE(case_one_extra_point_leaves_one_locked_point)
{
  // Without the extra point: every order of the three equal weights.
  std::vector<VertexId> order = {S1, S2, S3};
  std::map<std::size_t, unsigned int> without;
  do
    {
      SubdividedFacet m = case_one();
      FeasibleRegionSolver solver;
      ++without[m.suppress(order, solver).size()];
  } while (std::next_permutation(order.begin(), order.end()));
  for (const auto &[n, count] : without)
    BOOST_TEST_MESSAGE("without P: " << count << " of 6 orders leave " << n << " locked points");
  // Measured: half the orders lock 2 points (as the George-Du elements of
  // Fig. 8c do), half lock 1.
  BOOST_TEST(without[2] == 3u);
  BOOST_TEST(without[1] == 3u);
  // With it (§3.2.2, Fig. 8b): P at the barycentre of S1 S2 S3, suppressed last.
  SubdividedFacet m = case_one();
  std::vector<TetId> scratch;
  for (const VertexId s : {S1, S2, S3})
    BOOST_TEST(steiner_weight(m.mesh, m.bc, 0, s, scratch) == 2u);
  const VertexId p = add_equal_weight_point(m.mesh, m.bc, m.regions, 0, scratch);
  BOOST_TEST_REQUIRE(p != invalid_vertex);
  BOOST_TEST(check_validity(m.mesh).valid());
  BOOST_TEST(m.bc.facet_steiner[0].size() == 4u);
  FeasibleRegionSolver solver;
  const auto locked = m.suppress({S1, S2, S3, p}, solver);
  BOOST_TEST_MESSAGE("with P: locked " << locked.size());
  BOOST_TEST(locked == (std::vector<VertexId>{p}), boost::test_tools::per_element());
  m.check_input_faces();
  m.relocate_all({S1, S2, S3, p}, solver);
}

BOOST_AUTO_TEST_CASE(case_one_with_the_extra_point_every_order_locks_one)
{
  std::vector<VertexId> order = {S1, S2, S3};
  do
    {
      SubdividedFacet m = case_one();
      std::vector<TetId> scratch;
      const VertexId p = add_equal_weight_point(m.mesh, m.bc, m.regions, 0, scratch);
      BOOST_TEST_REQUIRE(p != invalid_vertex);
      std::vector<VertexId> with_p = order;
      with_p.push_back(p);
      FeasibleRegionSolver solver;
      BOOST_TEST(m.suppress(with_p, solver).size() == 1u);
      m.relocate_all(with_p, solver);
  } while (std::next_permutation(order.begin(), order.end()));
}

BOOST_AUTO_TEST_CASE(unequal_weights_get_no_extra_point)
{
  SubdividedFacet m = fig7();
  std::vector<TetId> scratch;
  BOOST_TEST(add_equal_weight_point(m.mesh, m.bc, m.regions, 0, scratch) == invalid_vertex);
  BOOST_TEST(m.bc.facet_steiner[0].size() == 4u);
}

BOOST_AUTO_TEST_CASE(case_two_extra_point)
{
  std::vector<VertexId> order = {S1, S2, S3, S4};
  std::map<std::size_t, unsigned int> without, with;
  do
    {
      {
        SubdividedFacet m = case_two();
        FeasibleRegionSolver solver;
        ++without[m.suppress(order, solver).size()];
      }
      SubdividedFacet m = case_two();
      std::vector<TetId> scratch;
      for (const VertexId s : {S1, S2, S3, S4})
        BOOST_TEST(steiner_weight(m.mesh, m.bc, 0, s, scratch) == 3u);
      const VertexId p = add_equal_weight_point(m.mesh, m.bc, m.regions, 0, scratch);
      BOOST_TEST_REQUIRE(p != invalid_vertex);
      std::vector<VertexId> with_p = order;
      with_p.push_back(p);
      FeasibleRegionSolver solver;
      ++with[m.suppress(with_p, solver).size()];
      m.relocate_all(with_p, solver);
  } while (std::next_permutation(order.begin(), order.end()));
  for (const auto &[n, count] : without)
    BOOST_TEST_MESSAGE("without P: " << count << " of 24 orders leave " << n << " locked points");
  for (const auto &[n, count] : with)
    BOOST_TEST_MESSAGE("with P: " << count << " of 24 orders leave " << n << " locked points");
  // The order recover_boundary() uses: equal weights by id, then P.
  for (const bool extra : {false, true})
    {
      SubdividedFacet m = case_two();
      std::vector<TetId> scratch;
      std::vector<VertexId> ids = {S1, S2, S3, S4};
      if (extra)
        ids.push_back(add_equal_weight_point(m.mesh, m.bc, m.regions, 0, scratch));
      FeasibleRegionSolver solver;
      const auto locked = m.suppress(ids, solver);
      BOOST_TEST_MESSAGE((extra ? "with" : "without") << " P, id order: " << locked.size() << " locked");
      BOOST_TEST(locked.size() == 3u);
    }
  // Measured, and not the paper's gain: it has P and S4 locked (2) with P
  // and 3 without, for its own suppression.  Ours, with P last and fans
  // clipped towards it, leaves 2 in 8 orders and 3 in 16; without P, 1 in
  // 2 orders, 2 in 11 and 3 in 11.  A change here is a change of the
  // suppression.
  BOOST_TEST(with[2] == 8u);
  BOOST_TEST(with[3] == 16u);
  BOOST_TEST(without[1] == 2u);
  BOOST_TEST(without[2] == 11u);
  BOOST_TEST(without[3] == 11u);
}
