/**
 * The OFF reader: corpus files read as the manifest says, and malformed
 * files made here rejected with the file, the line and the element named.
 */
#define BOOST_TEST_MODULE io_off
#include <intact/geometry/predicates.h>
#include <intact/io/read_off.h>
#include <intact/io/read_surface.h>
#include <intact/io/triangulate_polygon.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace intact;

namespace
{
  const std::string corpus = INTACT_CORPUS_DIR;

  std::string
  write_temp(const std::string &name, const std::string &text)
  {
    const auto dir = std::filesystem::temp_directory_path() / "intact_test_io_off";
    std::filesystem::create_directories(dir);
    const auto path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  }

  /// Reads a malformed file and returns the error (line, problem).
  InputError
  error_of(const std::string &name, const std::string &text)
  {
    const std::string path = write_temp(name, text);
    try
      {
        read_off(path);
      }
    catch (const InputError &e)
      {
        BOOST_TEST(e.file == path);
        return e;
      }
    BOOST_FAIL("accepted a malformed file: " + name);
    throw;
  }

  double
  area(const SurfaceMesh &s)
  {
    double a = 0;
    for (const auto &t : s.triangles)
      {
        const Point3 &p = s.points[t[0]], &q = s.points[t[1]], &r = s.points[t[2]];
        const double ux = q[0] - p[0], uy = q[1] - p[1], uz = q[2] - p[2];
        const double vx = r[0] - p[0], vy = r[1] - p[1], vz = r[2] - p[2];
        a += 0.5 * std::sqrt((uy * vz - uz * vy) * (uy * vz - uz * vy) + (uz * vx - ux * vz) * (uz * vx - ux * vz) +
                             (ux * vy - uy * vx) * (ux * vy - uy * vx));
      }
    return a;
  }
} // namespace

BOOST_AUTO_TEST_CASE(corpus_files_read_as_the_manifest_says)
{
  const SurfaceMesh cube = read_off(corpus + "/cgal/cube.off");
  BOOST_TEST(cube.points.size() == 8u);
  BOOST_TEST(cube.triangles.size() == 12u);
  // 3torus.off has 23 quadrilateral facets: 46 triangles (MANIFEST.tsv).
  const SurfaceMesh torus = read_off(corpus + "/cgal/3torus.off");
  BOOST_TEST(torus.points.size() == 19u);
  BOOST_TEST(torus.triangles.size() == 46u);
  BOOST_TEST(torus.polygon_of.back() == 22u);
  BOOST_TEST(std::all_of(torus.tags.begin(), torus.tags.end(), [](int t) { return t == 0; }));
}

BOOST_AUTO_TEST_CASE(non_convex_planar_facet_is_triangulated_without_new_vertices)
{
  // An L-shaped hexagon of area 3.
  const std::string path = write_temp("l_shape.off", "OFF\n6 1 0\n0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n6 0 1 2 3 4 5\n");
  const SurfaceMesh s = read_off(path);
  BOOST_TEST(s.points.size() == 6u);
  BOOST_TEST(s.triangles.size() == 4u);
  BOOST_TEST(std::abs(area(s) - 3.0) < 1e-12);
}

BOOST_AUTO_TEST_CASE(malformed_files_are_named_precisely)
{
  {
    const std::string missing = (std::filesystem::temp_directory_path() / "intact_no_such_file.off").string();
    BOOST_CHECK_THROW(read_off(missing), InputError);
  }
  const InputError header = error_of("header.off", "PLY\n3 1 0\n");
  BOOST_TEST(header.line == 1u);
  BOOST_TEST(header.problem.find("not an OFF file") != std::string::npos);

  const InputError empty = error_of("empty.off", "");
  BOOST_TEST(empty.problem.find("ends before the OFF header") != std::string::npos);

  const InputError negative = error_of("negative.off", "OFF\n-3 1 0\n");
  BOOST_TEST(negative.problem.find("negative") != std::string::npos);

  // A count far larger than the file: an error at the end, no huge allocation.
  const InputError truncated = error_of("truncated.off", "OFF\n2000000000 1 0\n0 0 0\n1 0 0\n");
  BOOST_TEST(truncated.problem.find("ends before vertex 2 of 2000000000") != std::string::npos);

  const InputError nan = error_of("nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
  BOOST_TEST(nan.line == 4u);
  BOOST_TEST(nan.problem.find("vertex 1") != std::string::npos);

  const InputError word = error_of("word.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n");
  BOOST_TEST(word.problem.find("vertex 1: expected three numbers") != std::string::npos);

  const InputError range = error_of("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  BOOST_TEST(range.line == 6u);
  BOOST_TEST(range.problem.find("facet 0 names vertex 7") != std::string::npos);

  const InputError negative_index = error_of("neg_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n");
  BOOST_TEST(negative_index.problem.find("names vertex -1") != std::string::npos);

  const InputError bent = error_of("bent.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0.5\n4 0 1 2 3\n");
  BOOST_TEST(bent.problem.find("not planar") != std::string::npos);

  const InputError two = error_of("two.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n");
  BOOST_TEST(two.problem.find("three vertices") != std::string::npos);

  const InputError short_facet = error_of("short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n");
  BOOST_TEST(short_facet.problem.find("expected 3 vertex indices") != std::string::npos);

  const InputError no_facets = error_of("no_facets.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  BOOST_TEST(no_facets.problem.find("ends before facet 1 of 2") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(comments_colours_and_counts_on_the_header_line)
{
  const std::string path =
    write_temp("coff.off", "COFF 3 1 0 # counts on the header line\n# a comment\n0 0 0 255 0 0 255\n\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2 10 20 30\n");
  const SurfaceMesh s = read_off(path);
  BOOST_TEST(s.points.size() == 3u);
  BOOST_TEST(s.triangles.size() == 1u);
  BOOST_TEST(s.points[1][0] == 1.0);
}

// A large convex polygon (a CAD cap): n - 2 triangles, each turning as the
// polygon does, covering its area, and balanced: no vertex in more than
// about 2 log2(n) of them, where a fan puts one vertex in all n - 2.  The
// recovery meshes such balanced caps of 800 vertices where fans failed.
BOOST_AUTO_TEST_CASE(a_large_convex_polygon_is_triangulated_balanced)
{
  const std::size_t n = 2000;
  std::vector<Point3> points;
  std::vector<VertexId> polygon;
  for (std::size_t i = 0; i < n; ++i)
    {
      const double a = 2 * 3.14159265358979323846 * double(i) / double(n);
      points.push_back({std::cos(a), std::sin(a), 0.5});
      polygon.push_back(VertexId(i));
    }
  std::string why;
  const auto triangles = triangulate_polygon(points, polygon, why);
  BOOST_TEST_REQUIRE(triangles.has_value(), why);
  BOOST_TEST(triangles->size() == n - 2);
  std::vector<std::size_t> degree(n, 0);
  double area = 0, polygon_area = 0;
  for (const auto &t : *triangles)
    {
      const Point3 &a = points[t[0]], &b = points[t[1]], &c = points[t[2]];
      BOOST_TEST(orient2d(a, b, c) > 0);
      area += ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
      for (const VertexId v : t)
        ++degree[v];
    }
  for (std::size_t i = 0; i < n; ++i)
    {
      const Point3 &p = points[i], &q = points[(i + 1) % n];
      polygon_area += (p[0] * q[1] - q[0] * p[1]) / 2;
    }
  BOOST_TEST(area == polygon_area, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(*std::max_element(degree.begin(), degree.end()) <= 2 * std::size_t(std::log2(double(n))) + 4);
}

// Hostile files read by the library directly (tests/test_hostile_inputs.sh
// runs them through the tools): each refused with the line and the cause,
// nothing echoed at length.
BOOST_AUTO_TEST_CASE(hostile_files_are_refused_by_the_readers_themselves)
{
  const std::string tet = "4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  // Data past the counts (a count too low drops a shell unseen otherwise).
  const InputError past = error_of("past.off", "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  BOOST_TEST(past.line == 10u);
  BOOST_TEST(past.problem.find("data past the declared 4 vertices and 3 facets") != std::string::npos);
  // A word after a vertex's numbers.
  BOOST_TEST(error_of("word.off", "OFF\n4 4 0\n0 0 0 x\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
               .problem.find("vertex 0: 'x' after its numbers is not a number") != std::string::npos);
  // An endless line: refused at the cap, and the message stays short.
  const InputError endless = error_of("endless.off", "OFF\n" + std::string(3u << 20, '7'));
  BOOST_TEST(endless.problem.find("line longer than 1048576 characters") != std::string::npos);
  BOOST_TEST(std::string(endless.what()).size() < 400u);
  // A header of invisible bytes is shown escaped.
  BOOST_TEST(error_of("binary.off", std::string("OF\x01\xff\n") + tet).problem.find("'OF\\x01\\xff'") !=
             std::string::npos);
  // A byte-order mark is skipped.
  BOOST_TEST(read_off(write_temp("bom.off", "\xEF\xBB\xBFOFF\n" + tet)).triangles.size() == 4u);
  // A directory is an access error, not invalid input.
  const auto dir = std::filesystem::temp_directory_path() / "intact_test_io_off" / "folder.off";
  std::filesystem::create_directories(dir);
  BOOST_CHECK_THROW(read_off(dir.string()), FileAccessError);
  const auto zero = std::filesystem::temp_directory_path() / "intact_test_io_off" / "zero.off";
  std::filesystem::remove(zero);
  std::filesystem::create_symlink("/dev/zero", zero);
  try
    {
      read_surface(zero.string());
      BOOST_FAIL("/dev/zero was read as a surface");
    }
  catch (const FileAccessError &e)
    {
      BOOST_TEST(e.problem.find("is not a regular file") != std::string::npos);
    }
}
