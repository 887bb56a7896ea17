// The file route a Gmsh and deal.II user takes: Gmsh makes tagged, named
// surfaces of a multi-region model, intact reads them (read_surface),
// fills the regions (mesh_surface) and writes .msh, and both deal.II's GridIn::read_msh
// (stream and file-name overloads) and the Gmsh SDK read the result.
// Asserted: material id = region, boundary id = the input's physical
// surface number on boundary faces only, no interface face with a
// boundary id, cells per material as meshed, and the names kept.
#define BOOST_TEST_MODULE file_route
#include <intact/geometry/quality.h>
#include <intact/io/read_surface.h>
#include <intact/io/write_msh.h>
#include <intact/mesh_surface.h>

#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/tria.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <gmsh.h>

#include "mesh_properties.h"

#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

using namespace intact;

namespace
{
  struct Physical
  {
    int tag;
    std::string name;
    std::vector<int> surfaces;
  };

  /**
   * A channel [0,4]x[0,1]x[0,1] holding @p n_spheres nested spheres about
   * (2, 0.5, 0.5), fragmented into conforming volumes, meshed in 2D and
   * written to @p path (MSH 4.1) with the physical surfaces of @p groups:
   * each names the channel's sides (0: walls, 1: inlet x=0, 2: outlet
   * x=4) or a sphere (3 + i).
   */
  void
  make_model(const std::string &path, const int n_spheres, const std::vector<std::pair<int, std::string>> &tags)
  {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::model::add("channel");
    const int box = gmsh::model::occ::addBox(0, 0, 0, 4, 1, 1);
    std::vector<std::pair<int, int>> tools;
    for (int i = 0; i < n_spheres; ++i)
      tools.push_back({3, gmsh::model::occ::addSphere(2, 0.5, 0.5, 0.35 - 0.17 * i)});
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> map;
    gmsh::model::occ::fragment({{3, box}}, tools, out, map);
    gmsh::model::occ::synchronize();
    std::map<int, std::vector<int>> members;
    gmsh::vectorpair surfaces;
    gmsh::model::getEntities(surfaces, 2);
    for (const auto &[dim, s] : surfaces)
      {
        double x0, y0, z0, x1, y1, z1;
        gmsh::model::getBoundingBox(dim, s, x0, y0, z0, x1, y1, z1);
        int which = 0;
        if (x1 - x0 < 1e-6)
          which = x0 < 1 ? 1 : 2;
        else if (x1 - x0 < 1.0)
          which = 3 + (x1 - x0 < 0.5 ? 1 : 0); // the inner sphere is the smaller
        members[which].push_back(s);
      }
    for (std::size_t w = 0; w < tags.size(); ++w)
      if (!members[int(w)].empty())
        {
          gmsh::model::addPhysicalGroup(2, members[int(w)], tags[w].first);
          gmsh::model::setPhysicalName(2, tags[w].first, tags[w].second);
        }
    // Physical volumes: the channel 100 "fluid", the spheres 200 "solid"
    // and 300 "core" (outer to inner), told apart by their size.
    gmsh::vectorpair volumes;
    gmsh::model::getEntities(volumes, 3);
    for (const auto &[dim, v] : volumes)
      {
        double x0, y0, z0, x1, y1, z1;
        gmsh::model::getBoundingBox(dim, v, x0, y0, z0, x1, y1, z1);
        const int physical = x1 - x0 > 1 ? 100 : x1 - x0 > 0.5 ? 200 : 300;
        gmsh::model::addPhysicalGroup(3, {v}, physical);
        gmsh::model::setPhysicalName(3, physical, physical == 100 ? "fluid" : physical == 200 ? "solid" : "core");
      }
    gmsh::option::setNumber("Mesh.MeshSizeMax", 0.2);
    gmsh::model::mesh::generate(2);
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::write(path);
    gmsh::finalize();
  }

  /// Reads @p path with GridIn, from a stream or by its name.
  void
  read_with_dealii(const std::string &path, const bool stream, dealii::Triangulation<3> &tria)
  {
    dealii::GridIn<3> in(tria);
    if (stream)
      {
        std::ifstream file(path);
        in.read_msh(file);
      }
    else
      in.read_msh(path);
  }

  /// Every property of the route on one model.
  void
  check_route(const std::string &name, const int n_spheres, const std::vector<std::pair<int, std::string>> &tags)
  {
    const std::string dir = std::filesystem::temp_directory_path() / ("intact_file_route_" + name);
    std::filesystem::create_directories(dir);
    const std::string surface_path = dir + "/surface.msh";
    make_model(surface_path, n_spheres, tags);

    const SurfaceMesh s = read_surface(surface_path);
    for (const auto &[tag, label] : tags)
      {
        BOOST_TEST(std::count(s.tags.begin(), s.tags.end(), tag) > 0, "tag " << tag << " read");
        BOOST_TEST(s.tag_names.at(tag) == label);
      }
    const MeshResult r = mesh_surface(s);
    for (const SurfaceProblem &p : r.problems)
      BOOST_TEST_MESSAGE(p.message);
    BOOST_TEST_REQUIRE(int(r.status) == int(MeshStatus::success));
    testing::check_recovered_mesh(r.surface, r.mesh, false);
    std::map<int, std::size_t> cells_per_region;
    for (const int region : r.mesh.regions)
      ++cells_per_region[region];
    BOOST_TEST(cells_per_region.size() == std::size_t(n_spheres + 1));
    // The physical volumes number the regions, each the one its Gmsh
    // volume fills: the fluid, with the channel's walls, is the largest by
    // volume; each sphere's region lies inside it.
    std::map<int, double> volume_per_region;
    for (std::size_t i = 0; i < r.mesh.tets.size(); ++i)
      {
        const auto &t = r.mesh.tets[i];
        volume_per_region[r.mesh.regions[i]] +=
          signed_volume(r.mesh.points[t[0]], r.mesh.points[t[1]], r.mesh.points[t[2]], r.mesh.points[t[3]]);
      }
    const std::vector<int> expected_regions = n_spheres == 1 ? std::vector<int>{100, 200} : std::vector<int>{100, 200, 300};
    BOOST_TEST_REQUIRE(volume_per_region.size() == expected_regions.size());
    for (std::size_t i = 0; i < expected_regions.size(); ++i)
      BOOST_TEST(volume_per_region.count(expected_regions[i]) == 1u, "region " << expected_regions[i]);
    // Each sphere's region holds exactly the volume its tagged triangles
    // enclose (the inner sphere's taken out of the outer's).
    const auto enclosed = [&s](const int tag) {
      double v = 0;
      for (std::size_t k = 0; k < s.triangles.size(); ++k)
        if (s.tags[k] == tag)
          v += signed_volume({2, 0.5, 0.5}, s.points[s.triangles[k][0]], s.points[s.triangles[k][1]],
                             s.points[s.triangles[k][2]]);
      return std::abs(v);
    };
    const int outer = tags[3].first, inner = n_spheres > 1 ? tags[4].first : 0;
    BOOST_TEST(volume_per_region[200] == enclosed(outer) - (inner ? enclosed(inner) : 0.0),
               boost::test_tools::tolerance(1e-12));
    if (inner)
      BOOST_TEST(volume_per_region[300] == enclosed(inner), boost::test_tools::tolerance(1e-12));
    BOOST_TEST(s.region_names.at(100) == "fluid");

    // The default file: deal.II reads it, by stream and by name.
    const std::string volume_path = dir + "/volume.msh";
    write_volume_mesh(volume_path, r.mesh, r.surface);
    std::set<int> wall_tags;
    for (std::size_t w = 0; w < 3 && w < tags.size(); ++w)
      wall_tags.insert(tags[w].first);
    for (const bool stream : {true, false})
      BOOST_TEST_CONTEXT(name << (stream ? ", stream" : ", file name"))
      {
        dealii::Triangulation<3> tria;
        read_with_dealii(volume_path, stream, tria);
        BOOST_TEST(tria.n_active_cells() == r.mesh.tets.size());
        std::map<int, std::size_t> cells_per_material;
        std::set<int> boundary_ids;
        for (const auto &cell : tria.active_cell_iterators())
          {
            ++cells_per_material[int(cell->material_id())];
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                boundary_ids.insert(int(cell->face(f)->boundary_id()));
              else
                BOOST_TEST(cell->face(f)->boundary_id() == dealii::numbers::internal_face_boundary_id);
          }
        BOOST_TEST(cells_per_material == cells_per_region);
        for (const auto &[m, n] : cells_per_material)
          BOOST_TEST_MESSAGE("material " << m << ": " << n << " cells");
        BOOST_TEST(boundary_ids == wall_tags);
      }

    // With the interfaces: Gmsh reads every group back, by number and name.
    MshOptions with_interfaces;
    with_interfaces.interface_elements = true;
    const std::string full_path = dir + "/volume_interfaces.msh";
    write_volume_mesh(full_path, r.mesh, r.surface, with_interfaces);
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::open(full_path);
    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups, 2);
    std::map<int, std::string> read_names;
    for (const auto &[dim, tag] : groups)
      gmsh::model::getPhysicalName(dim, tag, read_names[tag]);
    std::map<int, std::string> expected(tags.begin(), tags.end());
    BOOST_TEST(read_names == expected);
    gmsh::model::getPhysicalGroups(groups, 3);
    std::map<int, std::string> volume_names;
    for (const auto &[dim, tag] : groups)
      gmsh::model::getPhysicalName(dim, tag, volume_names[tag]);
    BOOST_TEST(volume_names.at(100) == "fluid");
    BOOST_TEST(volume_names.at(200) == "solid");
    std::map<int, std::size_t> tets_per_volume;
    for (const auto &[dim, tag] : groups)
      {
        std::vector<int> entities;
        gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
        for (const int e : entities)
          {
            std::vector<std::size_t> element_tags, node_tags;
            gmsh::model::mesh::getElementsByType(4, element_tags, node_tags, e);
            tets_per_volume[tag] += element_tags.size();
          }
      }
    gmsh::finalize();
    std::map<int, std::size_t> expected_tets(cells_per_region.begin(), cells_per_region.end());
    BOOST_TEST(tets_per_volume == expected_tets);
    std::filesystem::remove_all(dir);
  }
} // namespace

BOOST_AUTO_TEST_CASE(two_regions_keep_their_tags_and_names)
{
  check_route("two", 1, {{10, "walls"}, {11, "inlet"}, {12, "outlet"}, {20, "sphere"}});
}

BOOST_AUTO_TEST_CASE(three_nested_regions_keep_their_tags_and_names)
{
  check_route("three", 2, {{10, "walls"}, {11, "inlet"}, {12, "outlet"}, {20, "outer shell"}, {30, "core"}});
}
