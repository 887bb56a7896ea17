// The OBJ reader: the record forms real files use, and errors that name
// the line and the element.
#define BOOST_TEST_MODULE io_obj
#include <intact/io/read_obj.h>
#include <intact/io/read_surface.h>

#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>

using namespace intact;

namespace
{
  std::string
  write_temp(const std::string &name, const std::string &text)
  {
    const auto path = std::filesystem::temp_directory_path() / ("intact_test_io_obj_" + name);
    std::ofstream(path) << text;
    return path.string();
  }

  const std::string tetrahedron = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
} // namespace

BOOST_AUTO_TEST_CASE(slashes_negative_indices_quads_and_groups)
{
  const std::string text = "# a comment\nmtllib x.mtl\no first\n" + tetrahedron +
                           "vt 0 0\nvn 0 0 1\ns off\nf 1/1/1 3/1/1 2/1/1\nf 1//1 2//1 4//1\n"
                           "g second\nf -4 -1 -2\nf 2 3 4\nv 2 0 0\nv 2 1 0\nf 2 5 6 3\n";
  const SurfaceMesh s = read_obj(write_temp("forms.obj", text));
  BOOST_TEST(s.points.size() == 6u);
  BOOST_TEST(s.triangles.size() == 6u); // four triangles and a quad
  BOOST_TEST((s.triangles[2] == std::array<VertexId, 3>{0, 3, 2}));
  BOOST_TEST(s.tags[0] == 0);
  BOOST_TEST(s.tags[2] == 1);
  BOOST_TEST(s.polygon_of.back() == 4u);
}

BOOST_AUTO_TEST_CASE(errors_name_the_line)
{
  auto message = [](const std::string &name, const std::string &text) {
    try
      {
        read_obj(write_temp(name, text));
      }
    catch (const InputError &e)
      {
        return std::string(e.what());
      }
    return std::string("no error");
  };
  BOOST_TEST(message("range.obj", tetrahedron + "f 1 2 9\n").find(":5: face 1 names vertex 9") != std::string::npos);
  BOOST_TEST(message("zero.obj", tetrahedron + "f 0 1 2\n").find("'0' is not a vertex index") != std::string::npos);
  BOOST_TEST(message("nan.obj", "v 0 nan 0\n").find(":1: vertex 1 has a non-finite") != std::string::npos);
  BOOST_TEST(message("short.obj", "v 0 0\n").find("expected three numbers") != std::string::npos);
  BOOST_TEST(message("empty.obj", tetrahedron).find("no faces") != std::string::npos);
  BOOST_TEST(message("bent.obj", tetrahedron + "f 1 2 3 4\n").find("face 1") != std::string::npos);
  BOOST_CHECK_THROW(read_surface(write_temp("x.stp", "x")), InputError);
  BOOST_CHECK_THROW(read_obj("/nonexistent/x.obj"), InputError);
}

// TetGen .smesh through read_surface: 1-based nodes, polygon facets with
// markers as tags, a hole point, and errors that name the node.
BOOST_AUTO_TEST_CASE(smesh_nodes_facets_markers_holes)
{
  const std::string text = "# part 1\n4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n"
                           "# part 2\n4 1\n3 1 3 2 5\n3 1 2 4 6\n3 1 4 3 7\n3 2 3 4 8\n"
                           "# part 3\n1\n1 0.1 0.1 0.1\n# part 4\n0\n";
  const SurfaceMesh s = read_surface(write_temp("tet.smesh", text));
  BOOST_TEST(s.points.size() == 4u);
  BOOST_TEST(s.triangles.size() == 4u);
  BOOST_TEST((s.triangles[0] == std::array<VertexId, 3>{0, 2, 1}));
  BOOST_TEST(s.tags[3] == 8);
  BOOST_TEST(s.holes.size() == 1u);
  try
    {
      read_surface(write_temp("bad.smesh", "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 0\n3 1 2 9\n"));
      BOOST_ERROR("no error");
    }
  catch (const InputError &e)
    {
      BOOST_TEST(std::string(e.what()).find(":7: facet 0 names node 9, outside 1..4") != std::string::npos);
    }
}

// TetGen .poly through read_surface: facets as blocks of polygons with a
// marker, a facet made of two polygons, and facets that cannot be
// triangulated (tests/test_io_tetgen.cc has the facets with holes).
BOOST_AUTO_TEST_CASE(poly_facets_of_several_polygons)
{
  // A unit cube: five quad facets, and the bottom given as two triangles of one facet.
  const std::string nodes = "8 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 1 1 0\n5 0 0 1\n6 1 0 1\n7 0 1 1\n8 1 1 1\n";
  const std::string text = nodes + "6 1\n"
                                   "2 0 1\n3 1 3 4\n3 1 4 2\n"
                                   "1 0 2\n4 5 6 8 7\n"
                                   "1 0 3\n4 1 2 6 5\n"
                                   "1 0 4\n4 3 7 8 4\n"
                                   "1 0 5\n4 1 5 7 3\n"
                                   "1 0 6\n4 2 4 8 6\n"
                                   "1\n1 0.5 0.5 0.5\n";
  const SurfaceMesh s = read_surface(write_temp("cube.poly", text));
  BOOST_TEST(s.points.size() == 8u);
  BOOST_TEST(s.triangles.size() == 12u);
  BOOST_TEST(s.tags[0] == 1);
  BOOST_TEST(s.tags[1] == 1);
  BOOST_TEST(s.polygon_of[1] == 0u);
  BOOST_TEST(s.tags.back() == 6);
  BOOST_TEST(s.holes.size() == 1u);
  const auto error_of = [](const std::string &name, const std::string &body) {
    try
      {
        read_surface(write_temp(name, body));
      }
    catch (const InputError &e)
      {
        return std::string(e.what());
      }
    return std::string("no error");
  };
  // A hole point that empties the whole facet leaves its corners in no triangle.
  BOOST_TEST(error_of("holed.poly", nodes + "1 0\n1 1\n4 1 2 4 3\n1 0.5 0.5 0\n")
               .find("facet 0 of 1: vertex 0 is outside the facet or inside one of its holes") != std::string::npos);
  // A segment that is not a diagonal of the facet: its corner 7 is off the plane z = 0.
  BOOST_TEST(error_of("segment.poly", nodes + "1 0\n2\n4 1 2 4 3\n2 1 7\n").find("facet 0 of 1: the facet is not planar") !=
             std::string::npos);
  BOOST_TEST(error_of("index.poly", nodes + "1 0\n1\n3 1 2 11\n").find("names node 11, outside 1..8") !=
             std::string::npos);
}
