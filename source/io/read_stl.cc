#include <intact/io/read_stl.h>

#include "io/line_reader.h"

#include <cmath>
#include <cstdint>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>

namespace intact
{
  namespace
  {
    /// Vertices by exact coordinates.
    class Merger
    {
    public:
      explicit Merger(SurfaceMesh &s)
        : s(s)
      {}
      VertexId
      operator()(const Point3 &p)
      {
        const auto [it, fresh] = ids.emplace(p, static_cast<VertexId>(s.points.size()));
        if (fresh)
          s.points.push_back(p);
        return it->second;
      }

    private:
      SurfaceMesh &s;
      std::map<Point3, VertexId> ids;
    };

    bool
    finite(const Point3 &p)
    {
      return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
    }

    SurfaceMesh
    read_binary(const std::string &path, std::ifstream &in, const std::uint32_t n)
    {
      SurfaceMesh s;
      Merger merge(s);
      in.seekg(84);
      char record[50];
      for (std::uint32_t k = 0; k < n; ++k)
        {
          if (!in.read(record, 50))
            throw InputError(path, 0, "binary STL: triangle " + std::to_string(k) + " of " + std::to_string(n) +
                                        " is cut off (the file is truncated)");
          std::array<VertexId, 3> t;
          for (int c = 0; c < 3; ++c)
            {
              float x[3];
              std::memcpy(x, record + 12 + 12 * c, 12);
              const Point3 p{x[0], x[1], x[2]};
              if (!finite(p))
                throw InputError(path, 0, "binary STL: triangle " + std::to_string(k) +
                                            " has a non-finite corner " + to_string(p));
              t[c] = merge(p);
            }
          s.triangles.push_back(t);
          s.tags.push_back(0);
          s.polygon_of.push_back(k);
        }
      return s;
    }

    SurfaceMesh
    read_ascii(const std::string &path)
    {
      internal::LineReader reader(path);
      SurfaceMesh s;
      Merger merge(s);
      std::string line;
      int solid = -1;
      std::vector<VertexId> corners;
      while (reader.next(line))
        {
          std::istringstream in(line);
          std::string word;
          in >> word;
          if (word == "solid")
            ++solid;
          else if (word == "vertex")
            {
              Point3 p;
              for (double &x : p)
                if (!internal::parse(in, x))
                  reader.fail("vertex: expected three numbers");
              if (!finite(p))
                reader.fail("vertex " + to_string(p) + " is not finite");
              corners.push_back(merge(p));
            }
          else if (word == "endloop")
            {
              if (corners.size() != 3)
                reader.fail("facet " + std::to_string(s.triangles.size()) + " has " + std::to_string(corners.size()) +
                            " vertices, not 3");
              s.triangles.push_back({corners[0], corners[1], corners[2]});
              s.tags.push_back(std::max(solid, 0));
              s.polygon_of.push_back(static_cast<std::uint32_t>(s.polygon_of.size()));
              corners.clear();
            }
          else if (word != "facet" && word != "outer" && word != "endfacet" && word != "endsolid")
            reader.fail("unexpected " + internal::quoted(word) + " in an ASCII STL file");
        }
      if (!corners.empty())
        reader.fail("the file ends inside a facet");
      if (s.triangles.empty())
        reader.fail("no facets in the file");
      return s;
    }
  } // namespace

  SurfaceMesh
  read_stl(const std::string &path)
  {
    require_regular_file(path);
    std::ifstream in(path, std::ios::binary);
    if (!in)
      throw FileAccessError(path, "cannot open the file");
    in.seekg(0, std::ios::end);
    const auto size = static_cast<std::uint64_t>(in.tellg());
    in.seekg(0);
    char header[84] = {};
    in.read(header, 84);
    std::uint32_t n = 0;
    std::memcpy(&n, header + 80, 4);
    // Binary when the size matches its count; an ASCII file starts with
    // "solid", but so do many binary headers, hence the size test first.
    if (size >= 84 && size == 84 + 50ull * n)
      return read_binary(path, in, n);
    // Text has no NUL bytes; binary headers often start with "solid" too.
    std::string start(static_cast<std::size_t>(std::min<std::uint64_t>(size, 1024)), '\0');
    in.clear();
    in.seekg(0);
    in.read(start.data(), static_cast<std::streamsize>(start.size()));
    const bool text = start.find('\0') == std::string::npos;
    if (std::strncmp(header, "solid", 5) != 0 || !text)
      throw InputError(path, 0,
                       size >= 84 ? "binary STL: the header announces " + std::to_string(n) + " triangles (" +
                                      std::to_string(84 + 50ull * n) + " bytes) but the file has " +
                                      std::to_string(size) + " bytes"
                                  : "not an STL file: too short for binary and no 'solid' keyword");
    return read_ascii(path);
  }
} // namespace intact
