// The MEDIT surface reader: sections, references as tags, quadrilaterals
// split, other sections skipped, comments; a round trip through intact's
// own MEDIT writer; errors naming the line and entry.
#define BOOST_TEST_MODULE io_medit
#include <intact/io/read_medit.h>
#include <intact/io/read_obj.h>
#include <intact/io/read_surface.h>
#include <intact/io/write_msh.h>
#include <intact/recovery/recover_boundary.h>

#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace intact;

namespace
{
  std::string
  write(const std::string &name, const std::string &text)
  {
    const std::string path = (std::filesystem::temp_directory_path() / ("intact_test_io_medit_" + name)).string();
    std::ofstream(path) << text;
    return path;
  }

  /// A unit cube: bottom and top as quadrilaterals (ref 1), the sides as triangles (ref 2..5).
  const char *cube = R"(MeshVersionFormatted 2
# a comment naming Triangles, which must not start a section
Dimension 3
Vertices
8
0 0 0 0
1 0 0 0
0 1 0 0
1 1 0 0
0 0 1 0   1 0 1 0
0 1 1 0
1 1 1 0
Corners
2
1 8
Quadrilaterals
2
1 3 4 2 1
5 6 8 7 1
Triangles 8
1 2 6 2   1 6 5 2
3 7 8 3   3 8 4 3
1 5 7 4   1 7 3 4
2 4 8 5   2 8 6 5
Edges
1
1 2 0
End
)";

  void
  expect_error(const std::string &text, const std::string &name, const std::string &words)
  {
    try
      {
        read_medit(write(name, text));
        BOOST_ERROR(name << ": no error");
      }
    catch (const InputError &e)
      {
        BOOST_TEST(std::string(e.what()).find(words) != std::string::npos, name << ": '" << e.what() << "'");
      }
  }
} // namespace

BOOST_AUTO_TEST_CASE(cube_with_quadrilaterals_and_extra_sections)
{
  const SurfaceMesh s = read_surface(write("cube.mesh", cube));
  BOOST_TEST_REQUIRE(s.points.size() == 8u);
  BOOST_TEST(s.triangles.size() == 12u);
  BOOST_TEST((s.points[4] == Point3{0, 0, 1}));
  BOOST_TEST((s.points[5] == Point3{1, 0, 1}));
  std::map<int, int> per_tag;
  for (const int t : s.tags)
    ++per_tag[t];
  BOOST_TEST(per_tag.at(1) == 4); // two quads, split
  BOOST_TEST(per_tag.at(2) == 2);
  BOOST_TEST(per_tag.at(5) == 2);
  const BoundaryRecovery r = recover_boundary(s);
  BOOST_TEST(r.report.success);
}

BOOST_AUTO_TEST_CASE(round_trip_through_the_writer)
{
  const SurfaceMesh s = read_surface(write("cube_in.mesh", cube));
  const BoundaryRecovery r = recover_boundary(s);
  BOOST_TEST_REQUIRE(r.report.success);
  std::ostringstream out;
  write_medit(out, r.mesh, s);
  const SurfaceMesh back = read_medit(write("cube_out.mesh", out.str()));
  BOOST_TEST((back.triangles == s.triangles));
  BOOST_TEST((back.tags == s.tags));
  for (std::size_t i = 0; i < s.points.size(); ++i)
    BOOST_TEST((back.points[i] == s.points[i]));
}

BOOST_AUTO_TEST_CASE(malformed_files_are_named)
{
  const std::string ok = cube;
  std::string bad_index = ok;
  bad_index.replace(bad_index.find("3 7 8 3"), 7, "3 7 9 3");
  expect_error(bad_index, "index.mesh", "Triangles entry 3 of 8 names vertex 9, outside 1..8");
  expect_error("MeshVersionFormatted 2\nDimension 2\n", "dim.mesh", "Dimension 2");
  expect_error("MeshVersionFormatted 2\nDimension 3\nVertices\n-3\n", "negative.mesh", "negative count");
  expect_error("MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\nSurfaces\n0\n", "unknown.mesh",
               "unknown MEDIT section 'Surfaces'");
  expect_error(ok.substr(0, ok.find("0 1 1 0")), "cut.mesh", "vertex 7 of 8");
  expect_error("MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 nan 0 0\n", "nan.mesh", "non-finite");
  expect_error("MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\nEnd\n", "empty.mesh",
               "needs Vertices and Triangles");
  // A count whose product with the entry size overflows (found by fuzzing).
  expect_error("MeshVersionFormatted 2\nDimension 3\nEdges\n9223372036854775807\n1 2 0\n", "huge.mesh",
               "Edges entry 2: expected a number");
}

// A reference beyond the range of a tag is refused, not truncated.
BOOST_AUTO_TEST_CASE(a_reference_beyond_int_is_refused)
{
  const auto path = (std::filesystem::temp_directory_path() / "intact_big_reference.mesh").string();
  std::ofstream(path) << "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
                         "Triangles\n4\n1 3 2 8589934593\n1 2 4 1\n1 4 3 1\n2 3 4 1\nEnd\n";
  try
    {
      read_medit(path);
      BOOST_FAIL("a reference of 8589934593 was accepted");
    }
  catch (const InputError &e)
    {
      BOOST_TEST(e.problem.find("reference 8589934593 is outside the range of a tag") != std::string::npos);
    }
}
