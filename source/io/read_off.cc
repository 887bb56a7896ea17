#include <intact/io/read_off.h>
#include <intact/io/triangulate_polygon.h>

#include "io/line_reader.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace intact
{
  namespace
  {
    /// What follows a vertex's coordinates or a facet's indices may only be
    /// numbers (COFF colours, normals): a word there means a broken line.
    void
    require_numbers(const internal::LineReader &reader, internal::Fields &rest, const std::string &what)
    {
      for (std::string_view field = rest.next(); !field.empty(); field = rest.next())
        {
          double x = 0;
          const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), x);
          if (error != std::errc() || end != field.data() + field.size())
            reader.fail(what + ": " + internal::quoted(field) + " after its numbers is not a number");
        }
    }
  } // namespace

  SurfaceMesh
  read_off(const std::string &path)
  {
    internal::LineReader reader(path);
    std::string line;
    reader.require(line, "the OFF header");
    std::istringstream header(line);
    std::string keyword;
    header >> keyword;
    if (keyword != "OFF" && keyword != "COFF" && keyword != "NOFF" && keyword != "CNOFF" && keyword != "NCOFF")
      reader.fail("not an OFF file (header " + internal::quoted(keyword) + ")");
    // The counts may follow the keyword on the same line.
    std::string rest;
    std::getline(header, rest);
    if (rest.find_first_not_of(" \t\r") == std::string::npos)
      reader.require(line, "the counts");
    else
      line = rest;
    std::istringstream counts(line);
    long long n_vertices = -1, n_faces = -1;
    if (!internal::parse(counts, n_vertices) || !internal::parse(counts, n_faces))
      reader.fail("expected the vertex and facet counts");
    if (n_vertices < 0 || n_faces < 0)
      reader.fail("negative count");

    SurfaceMesh surface;
    // Never reserve from an unchecked count: the vectors grow as lines come.
    for (long long i = 0; i < n_vertices; ++i)
      {
        reader.require_lazily(line, [&] { return "vertex " + std::to_string(i) + " of " + std::to_string(n_vertices); });
        internal::Fields s(line);
        Point3 p;
        for (double &x : p)
          if (!internal::parse(s, x))
            reader.fail("vertex " + std::to_string(i) + ": expected three numbers");
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
          reader.fail("vertex " + std::to_string(i) + " has a non-finite coordinate " + to_string(p));
        require_numbers(reader, s, "vertex " + std::to_string(i));
        surface.points.push_back(p);
      }
    for (long long f = 0; f < n_faces; ++f)
      {
        reader.require_lazily(line, [&] { return "facet " + std::to_string(f) + " of " + std::to_string(n_faces); });
        internal::Fields s(line);
        long long k = 0;
        if (!internal::parse(s, k) || k < 0)
          reader.fail("facet " + std::to_string(f) + ": expected its vertex count");
        const std::vector<VertexId> polygon = internal::read_polygon(reader, s, f, k, 0, n_vertices, "vertex");
        require_numbers(reader, s, "facet " + std::to_string(f));
        std::string why;
        const auto triangles = triangulate_polygon(surface.points, polygon, why);
        if (!triangles)
          reader.fail("facet " + std::to_string(f) + ": " + why);
        for (const auto &t : *triangles)
          {
            surface.triangles.push_back(t);
            surface.tags.push_back(0); // OFF names no surfaces
            surface.polygon_of.push_back(static_cast<std::uint32_t>(f));
          }
      }
    // Data past the declared counts is an error: a facet count too low
    // would otherwise drop the rest of the surface (an inner shell) unseen.
    if (reader.next(line))
      reader.fail("data past the declared " + std::to_string(n_vertices) + " vertices and " +
                  std::to_string(n_faces) + " facets: " + internal::quoted(line) +
                  " (is a count in the header too low?)");
    return surface;
  }
} // namespace intact
