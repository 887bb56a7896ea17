#include <intact/io/read_medit.h>
#include <intact/io/triangulate_polygon.h>

#include "io/line_reader.h"

#include <cmath>
#include <map>

namespace intact
{
  namespace
  {
    using internal::LineReader;

    /// Numbers per entry of the sections skipped (after the count).
    const std::map<std::string, int> skipped = {
      {"Edges", 3},       {"Corners", 1},        {"Ridges", 1},   {"RequiredVertices", 1}, {"RequiredEdges", 1},
      {"Tetrahedra", 5},  {"Hexahedra", 9},      {"Prisms", 7},   {"Normals", 3},          {"NormalAtVertices", 2},
      {"Tangents", 3},    {"TangentAtVertices", 2}, {"RequiredTriangles", 1}, {"Identifier", 0}, {"Geometry", 0}};

    /// The next number, reading further lines when this one is used up.
    template <typename T>
    T
    number(LineReader &reader, std::istringstream &s, std::string &line, const std::string &what)
    {
      T x{};
      while (!internal::parse(s, x))
        {
          if (!s.eof() || !reader.next(line))
            reader.fail(what + ": expected a number");
          s.clear();
          s.str(line);
        }
      return x;
    }
  } // namespace

  SurfaceMesh
  read_medit(const std::string &path)
  {
    LineReader reader(path);
    SurfaceMesh s;
    std::string line;
    bool has_vertices = false;
    while (reader.next(line))
      {
        std::istringstream in(line);
        std::string keyword;
        in >> keyword;
        if (keyword == "End")
          break;
        if (keyword == "MeshVersionFormatted" || keyword == "Dimension")
          {
            const int value = number<int>(reader, in, line, keyword);
            if (keyword == "Dimension" && value != 3)
              reader.fail("Dimension " + std::to_string(value) + ": intact reads 3D surfaces");
            continue;
          }
        const long long n = number<long long>(reader, in, line, keyword + " count");
        if (n < 0)
          reader.fail(keyword + ": negative count");
        if (keyword == "Vertices")
          {
            has_vertices = true;
            for (long long i = 0; i < n; ++i)
              {
                const std::string what = "vertex " + std::to_string(i + 1) + " of " + std::to_string(n);
                Point3 p;
                for (double &x : p)
                  x = number<double>(reader, in, line, what);
                number<long long>(reader, in, line, what + " reference");
                if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
                  reader.fail(what + " has a non-finite coordinate " + to_string(p));
                s.points.push_back(p);
              }
          }
        else if (keyword == "Triangles" || keyword == "Quadrilaterals")
          {
            const int k = keyword == "Triangles" ? 3 : 4;
            for (long long f = 0; f < n; ++f)
              {
                const std::string what = keyword + " entry " + std::to_string(f + 1) + " of " + std::to_string(n);
                std::vector<VertexId> polygon;
                for (int c = 0; c < k; ++c)
                  {
                    const long long v = number<long long>(reader, in, line, what);
                    if (v < 1 || v > static_cast<long long>(s.points.size()))
                      reader.fail(what + " names vertex " + std::to_string(v) + ", outside 1.." +
                                  std::to_string(s.points.size()));
                    polygon.push_back(static_cast<VertexId>(v - 1));
                  }
                const long long tag = number<long long>(reader, in, line, what + " reference");
                if (tag < std::numeric_limits<int>::min() || tag > std::numeric_limits<int>::max())
                  reader.fail(what + " reference " + std::to_string(tag) + " is outside the range of a tag (" +
                              std::to_string(std::numeric_limits<int>::min()) + " to " +
                              std::to_string(std::numeric_limits<int>::max()) + ")");
                std::string why;
                const auto triangles = triangulate_polygon(s.points, polygon, why);
                if (!triangles)
                  reader.fail(what + ": " + why);
                for (const auto &t : *triangles)
                  {
                    s.triangles.push_back(t);
                    s.tags.push_back(static_cast<int>(tag));
                  }
              }
          }
        else if (const auto it = skipped.find(keyword); it != skipped.end())
          // Entry by entry, not count * fields: a huge declared count would
          // overflow the product (found by tests/fuzz/run_fuzzers.sh).
          for (long long i = 0; i < n; ++i)
            for (int j = 0; j < it->second; ++j)
              number<double>(reader, in, line, keyword + " entry " + std::to_string(i + 1));
        else
          reader.fail("unknown MEDIT section " + internal::quoted(keyword));
      }
    if (!has_vertices || s.triangles.empty())
      throw InputError(path, 0, "a MEDIT surface needs Vertices and Triangles (or Quadrilaterals)");
    return s;
  }
} // namespace intact
