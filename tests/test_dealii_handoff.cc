// The hand-off to deal.II: a triangulation of intact's tets with material
// ids per region and boundary ids per tag, interfaces left to the material
// ids, and the way back.
#define BOOST_TEST_MODULE dealii_handoff
#include <intact/dealii/mesh_from_triangulation.h>
#include <intact/dealii/triangulation_from_mesh.h>
#include <intact/io/read_off.h>
#include <intact/recovery/recover_boundary.h>

#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include "test_support.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>
#include <string>

using namespace intact;

namespace
{
  /// Cube [lo, hi]^3 as 12 triangles (outward), appended with its own tag.
  void
  add_cube(SurfaceMesh &s, const double lo, const double hi, const int tag)
  {
    const auto base = static_cast<VertexId>(s.points.size());
    for (int i = 0; i < 8; ++i)
      s.points.push_back({i & 1 ? hi : lo, i & 2 ? hi : lo, i & 4 ? hi : lo});
    const int t[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto &f : t)
      {
        s.triangles.push_back({base + VertexId(f[0]), base + VertexId(f[1]), base + VertexId(f[2])});
        s.tags.push_back(tag);
      }
  }
} // namespace

BOOST_AUTO_TEST_CASE(tower_with_tags)
{
  SurfaceMesh s = read_off(std::string(INTACT_MESHES_DIR) + "/twisted_tower.off");
  for (std::size_t k = 0; k < s.tags.size(); ++k)
    s.tags[k] = int(k % 3) + 1;
  const BoundaryRecovery r = recover_boundary(s);
  BOOST_TEST_REQUIRE(r.report.success);
  dealii::Triangulation<3> tria;
  triangulation_from_mesh(r.mesh, s, tria);
  BOOST_TEST(tria.n_active_cells() == r.mesh.tets.size());
  double volume = 0;
  std::map<unsigned int, unsigned int> faces_per_id;
  for (const auto &cell : tria.active_cell_iterators())
    {
      BOOST_TEST(cell->measure() > 0);
      volume += cell->measure();
      BOOST_TEST(cell->material_id() == 1u);
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          ++faces_per_id[cell->face(f)->boundary_id()];
    }
  double enclosed = 0;
  for (const auto &t : s.triangles)
    {
      const Point3 &a = s.points[t[0]], &b = s.points[t[1]], &c = s.points[t[2]];
      enclosed += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                   a[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
    }
  BOOST_TEST(volume == std::abs(enclosed), boost::test_tools::tolerance(1e-12));
  // Every input triangle is a boundary face with its tag as boundary id.
  BOOST_TEST(faces_per_id.size() == 3u);
  for (const auto &[id, n] : faces_per_id)
    BOOST_TEST(n == s.triangles.size() / 3 + (id <= s.triangles.size() % 3 ? 1 : 0));
  // And back.
  const VolumeMesh back = mesh_from_triangulation(tria);
  BOOST_TEST(back.tets.size() == r.mesh.tets.size());
  BOOST_TEST(back.points == r.mesh.points);
}

BOOST_AUTO_TEST_CASE(nested_cubes_make_two_regions_and_an_interface)
{
  SurfaceMesh s;
  add_cube(s, 0.0, 1.0, 7);  // the channel's wall
  add_cube(s, 0.3, 0.7, 9);  // the solid's surface: the interface
  const BoundaryRecovery r = recover_boundary(s);
  BOOST_TEST_REQUIRE(r.report.success);
  BOOST_TEST(r.report.regions == 2u);
  dealii::Triangulation<3> tria;
  triangulation_from_mesh(r.mesh, s, tria); // would throw if an interface face had a boundary id
  unsigned int boundary = 0, interface = 0;
  std::map<unsigned int, double> volume;
  for (const auto &cell : tria.active_cell_iterators())
    {
      volume[cell->material_id()] += cell->measure();
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          {
            ++boundary;
            BOOST_TEST(cell->face(f)->boundary_id() == 7u);
          }
        else if (cell->neighbor(f)->material_id() != cell->material_id())
          ++interface;
    }
  BOOST_TEST(boundary == 12u);
  BOOST_TEST(interface == 2u * 12u); // seen from both sides
  BOOST_TEST(volume.size() == 2u);
  const double inner = 0.4 * 0.4 * 0.4;
  for (const auto &[id, v] : volume)
    BOOST_TEST((std::abs(v - inner) < 1e-12 || std::abs(v - (1 - inner)) < 1e-12));
}

// Solids touching along edges: deal.II takes the mesh (edges may have any
// number of cells round them), every input triangle is a boundary face,
// and each solid is a material of its own with its volume.
BOOST_AUTO_TEST_CASE(touching_solids_are_materials_of_their_own)
{
  for (const std::string kind : {"edge", "checkerboard"})
    BOOST_TEST_CONTEXT(kind)
    {
      const SurfaceMesh s = testing::touching_solids(kind);
      const BoundaryRecovery r = recover_boundary(s);
      BOOST_TEST_REQUIRE(r.report.success);
      dealii::Triangulation<3> tria;
      triangulation_from_mesh(r.mesh, s, tria);
      unsigned int boundary = 0;
      std::map<unsigned int, double> volume;
      for (const auto &cell : tria.active_cell_iterators())
        {
          volume[cell->material_id()] += cell->measure();
          for (const unsigned int f : cell->face_indices())
            boundary += cell->face(f)->at_boundary();
        }
      BOOST_TEST(boundary == s.triangles.size());
      BOOST_TEST(volume.size() == r.report.regions);
      for (const auto &[id, v] : volume)
        BOOST_TEST(v == 1.0, boost::test_tools::tolerance(1e-12));
    }
}
