// The PLY reader: ASCII and binary in both byte orders, extra properties
// and elements skipped, polygons triangulated, the corpus sphere; and an
// error naming the line or element for each malformed file.
#define BOOST_TEST_MODULE io_ply
#include <intact/io/read_obj.h>
#include <intact/io/read_surface.h>
#include <intact/io/read_off.h>
#include <intact/io/read_ply.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace intact;

namespace
{
  std::string
  temp_path(const std::string &name)
  {
    return (std::filesystem::temp_directory_path() / ("intact_test_io_ply_" + name)).string();
  }

  std::string
  write(const std::string &name, const std::string &text)
  {
    const std::string path = temp_path(name);
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  /// A unit cube: 8 corners (with a normal and a colour each), 6 quads, and an edge element.
  const char *cube_header = "ply\nformat %s 1.0\ncomment made by a test\nelement vertex 8\n"
                            "property float x\nproperty float y\nproperty double z\nproperty float nx\n"
                            "property uchar red\nelement face 6\nproperty list uchar int vertex_indices\n"
                            "property int flags\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n"
                            "end_header\n";
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};

  std::string
  header(const char *format)
  {
    char text[1024];
    std::snprintf(text, sizeof text, cube_header, format);
    return text;
  }

  template <typename T>
  void
  put(std::string &out, T x, const bool big)
  {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &x, sizeof(T));
    if (big != (std::endian::native == std::endian::big))
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
        std::swap(b[i], b[sizeof(T) - 1 - i]);
    out.append(reinterpret_cast<const char *>(b), sizeof(T));
  }

  std::string
  binary_cube(const bool big)
  {
    std::string out = header(big ? "binary_big_endian" : "binary_little_endian");
    for (int i = 0; i < 8; ++i)
      {
        put<float>(out, float(i & 1), big);
        put<float>(out, float((i >> 1) & 1), big);
        put<double>(out, double((i >> 2) & 1), big);
        put<float>(out, 0.5f, big);
        put<unsigned char>(out, 200, big);
      }
    for (const auto &q : quads)
      {
        put<unsigned char>(out, 4, big);
        for (const int v : q)
          put<int>(out, v, big);
        put<int>(out, 7, big);
      }
    put<int>(out, 0, big);
    put<int>(out, 1, big);
    return out;
  }

  std::string
  ascii_cube()
  {
    std::string out = header("ascii");
    for (int i = 0; i < 8; ++i)
      out += std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string((i >> 2) & 1) +
             " 0.5 200\n";
    for (const auto &q : quads)
      out += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
             std::to_string(q[3]) + " 7\n";
    return out + "0 1\n";
  }

  void
  check_cube(const SurfaceMesh &s)
  {
    BOOST_TEST_REQUIRE(s.points.size() == 8u);
    BOOST_TEST(s.triangles.size() == 12u);
    for (int i = 0; i < 8; ++i)
      BOOST_TEST((s.points[i] == Point3{double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)}));
    BOOST_TEST(s.polygon_of.size() == 12u);
    BOOST_TEST(s.polygon_of.back() == 5u);
  }

  void
  expect_error(const std::string &text, const std::string &name, const std::string &words)
  {
    const std::string path = write(name, text);
    try
      {
        read_ply(path);
        BOOST_ERROR(name << ": no error");
      }
    catch (const InputError &e)
      {
        BOOST_TEST(std::string(e.what()).find(words) != std::string::npos, name << ": '" << e.what() << "'");
      }
  }
} // namespace

BOOST_AUTO_TEST_CASE(ascii_and_binary_cubes)
{
  check_cube(read_ply(write("ascii.ply", ascii_cube())));
  check_cube(read_ply(write("le.ply", binary_cube(false))));
  check_cube(read_ply(write("be.ply", binary_cube(true))));
  check_cube(read_surface(write("upper.PLY", ascii_cube())));
}

BOOST_AUTO_TEST_CASE(corpus_sphere_matches_its_off)
{
  const SurfaceMesh ply = read_ply(INTACT_CORPUS_DIR "/cgal/sphere.ply");
  const SurfaceMesh off = read_off(INTACT_CORPUS_DIR "/cgal/sphere.off");
  BOOST_TEST(ply.points.size() == 162u);
  BOOST_TEST(ply.triangles.size() == 320u);
  BOOST_TEST((ply.points == off.points));
  // The same triangles, each with the same orientation (the files list them in another order).
  const auto canonical = [](std::vector<std::array<VertexId, 3>> t) {
    for (auto &f : t)
      std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    std::sort(t.begin(), t.end());
    return t;
  };
  BOOST_TEST((canonical(ply.triangles) == canonical(off.triangles)));
}

BOOST_AUTO_TEST_CASE(malformed_files_are_named)
{
  const std::string ascii = ascii_cube(), le = binary_cube(false);
  expect_error("solid x\n", "not_ply.ply", "not a PLY file");
  expect_error("ply\nformat ascii 1.0\nelement vertex 3\n", "no_end.ply", "no end_header");
  expect_error("ply\nformat zip 1.0\nend_header\n", "format.ply", "unknown PLY format");
  expect_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nelement face 0\n"
               "property list uchar int vertex_indices\nend_header\n0 0\n",
               "no_z.ply", "lacks x, y or z");
  expect_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n", "type.ply",
               "unknown property type");
  expect_error(ascii.substr(0, ascii.find("4 0 2 3 1")), "short.ply", "face 0 of 6: the file ends");
  std::string bad_index = ascii;
  bad_index.replace(bad_index.find("4 0 2 3 1"), 9, "4 0 2 3 9");
  expect_error(bad_index, "index.ply", "names vertex 9 of 8");
  std::string nan = ascii;
  nan.replace(nan.find("end_header\n") + 11, 1, "nan");
  expect_error(nan, "nan.ply", "non-finite");
  std::string word = ascii;
  word.replace(word.find("end_header\n") + 11, 1, "x1");
  expect_error(word, "word.ply", "'x1' is not a number");
  expect_error(le.substr(0, le.size() - 30), "truncated.ply", "truncated");
  std::string negative = ascii;
  negative.replace(negative.find("4 0 2 3 1"), 9, "4 0 2 3 -1");
  expect_error(negative, "negative.ply", "not a valid index");
}

// Counts the file cannot hold, and elements of no properties, are refused
// before any item is read (a 300-byte file declaring 10^18 items looped).
BOOST_AUTO_TEST_CASE(counts_beyond_the_file_are_refused_at_once)
{
  const auto dir = std::filesystem::temp_directory_path() / "intact_test_io_ply";
  std::filesystem::create_directories(dir);
  const auto refusal = [&](const std::string &name, const std::string &text) -> std::string {
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << text;
    try
      {
        read_ply(path);
      }
    catch (const InputError &e)
      {
        return e.problem;
      }
    return "";
  };
  const std::string vertex = "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string face = "element face 4\nproperty list uchar int vertex_indices\n";
  BOOST_TEST(refusal("junk.ply", "ply\nformat binary_little_endian 1.0\nelement junk 1000000000000000000\n" + vertex +
                                   face + "end_header\n")
               .find("'junk' declares 1000000000000000000 items but has no properties") != std::string::npos);
  BOOST_TEST(refusal("many.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
                                   "property float y\nproperty float z\n" +
                                   face + "end_header\n")
               .find("more than the 0 bytes after the header can hold") != std::string::npos);
  BOOST_TEST(refusal("list_x.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty list uchar float x\nproperty "
                                     "float y\nproperty float z\n" +
                                     face + "end_header\n")
               .find("vertex property x is a list") != std::string::npos);
}
