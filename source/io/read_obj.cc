#include <intact/io/read_medit.h>
#include <intact/io/read_obj.h>
#include <intact/io/read_ply.h>
#include <intact/io/read_off.h>
#include <intact/io/read_smesh.h>
#include <intact/io/read_stl.h>
#include <intact/io/triangulate_polygon.h>

#include "io/line_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace intact
{
  namespace
  {
    /// The vertex index of one f token ("7", "7/2", "7//3", "-1"), 0-based.
    bool
    vertex_of(const std::string_view token, const long long n_vertices, long long &index)
    {
      const std::string_view first = token.substr(0, token.find('/'));
      long long i = 0;
      const auto [end, error] = std::from_chars(first.data(), first.data() + first.size(), i);
      if (error != std::errc() || end != first.data() + first.size() || i == 0)
        return false;
      index = i > 0 ? i - 1 : n_vertices + i;
      return true;
    }
  } // namespace

  SurfaceMesh
  read_obj(const std::string &path)
  {
    internal::LineReader reader(path);
    SurfaceMesh surface;
    std::string line;
    int group = 0;
    bool grouped = false;
    std::uint32_t n_polygons = 0;
    while (reader.next(line))
      {
        // In place, as in read_off(): no stream and no string per field.
        internal::Fields s(line);
        const std::string_view keyword = s.next();
        if (keyword == "v")
          {
            Point3 p;
            for (double &x : p)
              if (!internal::parse(s, x))
                reader.fail("vertex " + std::to_string(surface.points.size() + 1) + ": expected three numbers");
            if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
              reader.fail("vertex " + std::to_string(surface.points.size() + 1) + " has a non-finite coordinate " +
                          to_string(p));
            surface.points.push_back(p);
          }
        else if (keyword == "g" || keyword == "o")
          {
            // A new surface from the second group on (the first is tag 0).
            group += grouped && !surface.triangles.empty() ? 1 : 0;
            grouped = true;
          }
        else if (keyword == "f")
          {
            const auto n = static_cast<long long>(surface.points.size());
            std::vector<VertexId> polygon;
            for (std::string_view token = s.next(); !token.empty(); token = s.next())
              {
                long long index = -1;
                if (!vertex_of(token, n, index))
                  reader.fail("face " + std::to_string(n_polygons + 1) + ": " + internal::quoted(token) +
                              " is not a vertex index");
                if (index < 0 || index >= n)
                  reader.fail("face " + std::to_string(n_polygons + 1) + " names vertex " + std::string(token) +
                              ", outside 1.." + std::to_string(n) + " (vertices defined so far)");
                polygon.push_back(static_cast<VertexId>(index));
              }
            std::string why;
            const auto triangles = triangulate_polygon(surface.points, polygon, why);
            if (!triangles)
              reader.fail("face " + std::to_string(n_polygons + 1) + ": " + why);
            for (const auto &t : *triangles)
              {
                surface.triangles.push_back(t);
                surface.tags.push_back(group);
                surface.polygon_of.push_back(n_polygons);
              }
            ++n_polygons;
          }
      }
    if (surface.triangles.empty())
      reader.fail("no faces (f records) in the file");
    return surface;
  }
} // namespace intact
