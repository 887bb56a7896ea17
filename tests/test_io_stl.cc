// The STL reader: ASCII and binary, corners merged on exact coordinates,
// and clear errors for truncated or non-finite files.
#define BOOST_TEST_MODULE io_stl
#include <intact/io/read_obj.h>
#include <intact/io/read_surface.h>
#include <intact/io/read_off.h>
#include <intact/io/read_stl.h>

#include <boost/test/unit_test.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

using namespace intact;

namespace
{
  const std::string corpus = INTACT_CORPUS_DIR;

  std::string
  temp_path(const std::string &name)
  {
    return (std::filesystem::temp_directory_path() / ("intact_test_io_stl_" + name)).string();
  }

  const float corners[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

  std::string
  write_binary(const std::string &name, const unsigned int announced, const unsigned int written, const float bad = 0)
  {
    const std::string path = temp_path(name);
    std::ofstream out(path, std::ios::binary);
    char header[80] = "solid but binary";
    out.write(header, 80);
    out.write(reinterpret_cast<const char *>(&announced), 4);
    for (unsigned int k = 0; k < written; ++k)
      {
        float record[12] = {};
        for (int c = 0; c < 3; ++c)
          for (int d = 0; d < 3; ++d)
            record[3 + 3 * c + d] = corners[faces[k % 4][c]][d];
        if (k == 2)
          record[4] += bad;
        out.write(reinterpret_cast<const char *>(record), 48);
        out.write("\0\0", 2);
      }
    return path;
  }

  std::string
  message(const std::string &path)
  {
    try
      {
        read_stl(path);
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "no error";
  }
} // namespace

BOOST_AUTO_TEST_CASE(ascii_with_two_solids)
{
  std::string text;
  for (int solid = 0; solid < 2; ++solid)
    {
      text += "solid part" + std::to_string(solid) + "\n";
      for (int k = 0; k < 4; ++k)
        {
          text += "  facet normal 0 0 0\n    outer loop\n";
          for (int c = 0; c < 3; ++c)
            {
              const float *p = corners[faces[k][c]];
              text += "      vertex " + std::to_string(p[0] + 2 * solid) + " " + std::to_string(p[1]) + " " +
                      std::to_string(p[2]) + "\n";
            }
          text += "    endloop\n  endfacet\n";
        }
      text += "endsolid\n";
    }
  const std::string path = temp_path("two.stl");
  std::ofstream(path) << text;
  const SurfaceMesh s = read_surface(path);
  BOOST_TEST(s.points.size() == 8u); // 24 corners merged into 8 vertices
  BOOST_TEST(s.triangles.size() == 8u);
  BOOST_TEST(s.tags.front() == 0);
  BOOST_TEST(s.tags.back() == 1);
}

BOOST_AUTO_TEST_CASE(binary_and_its_errors)
{
  const SurfaceMesh s = read_stl(write_binary("ok.stl", 4, 4));
  BOOST_TEST(s.points.size() == 4u);
  BOOST_TEST(s.triangles.size() == 4u);
  BOOST_TEST((s.triangles[3] == std::array<VertexId, 3>{s.triangles[1][1], s.triangles[0][1], s.triangles[1][2]}));
  BOOST_TEST(message(write_binary("short.stl", 5, 4)).find("announces 5 triangles") != std::string::npos);
  BOOST_TEST(message(write_binary("nan.stl", 4, 4, std::numeric_limits<float>::quiet_NaN()))
               .find("triangle 2 has a non-finite corner") != std::string::npos);
  const std::string tiny = temp_path("tiny.stl");
  std::ofstream(tiny) << "xyz";
  BOOST_TEST(message(tiny).find("not an STL file") != std::string::npos);
  BOOST_TEST(message(temp_path("absent.stl")).find("cannot open") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(corpus_sphere_stl_is_the_sphere_off)
{
  const SurfaceMesh stl = read_stl(corpus + "/cgal/sphere.stl");
  const SurfaceMesh off = read_off(corpus + "/cgal/sphere.off");
  BOOST_TEST(stl.triangles.size() == off.triangles.size());
  BOOST_TEST(stl.points.size() == off.points.size());
}
