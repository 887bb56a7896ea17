#include <intact/io/read_smesh.h>
#include <intact/io/triangulate_polygon.h>

#include "io/line_reader.h"

#include <cmath>

namespace intact
{
  namespace
  {
    /// "index x y z ..." of node or hole @p what; extra fields are ignored.
    Point3
    indexed_point(const internal::LineReader &reader, const std::string &line, const std::string &what,
                  long long &index)
    {
      std::istringstream in(line);
      Point3 p;
      if (!internal::parse(in, index) || !internal::parse(in, p[0]) || !internal::parse(in, p[1]) ||
          !internal::parse(in, p[2]))
        reader.fail(what + ": expected its index and three coordinates");
      return p;
    }

    /// "count dim attributes markers" and the node lines after it.
    void
    read_nodes(internal::LineReader &reader, const std::string &header, SurfaceMesh &s, long long &first_index)
    {
      std::istringstream h(header);
      long long n = -1, dim = 3;
      if (!internal::parse(h, n) || n < 0)
        reader.fail("expected the node count");
      internal::parse(h, dim);
      if (dim != 3)
        reader.fail("nodes of dimension " + std::to_string(dim) + ", not 3");
      std::string line;
      for (long long i = 0; i < n; ++i)
        {
          reader.require(line, "node " + std::to_string(i) + " of " + std::to_string(n));
          long long index = 0;
          const Point3 p = indexed_point(reader, line, "node " + std::to_string(i), index);
          if (i == 0)
            first_index = index;
          if (index != first_index + i)
            reader.fail("node " + std::to_string(i) + " has index " + std::to_string(index) + ", expected " +
                        std::to_string(first_index + i));
          if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
            reader.fail("node " + std::to_string(index) + " has a non-finite coordinate " + to_string(p));
          s.points.push_back(p);
        }
    }
  } // namespace

  SurfaceMesh
  read_smesh(const std::string &path)
  {
    internal::LineReader reader(path);
    SurfaceMesh s;
    std::string line;
    reader.require(line, "the node list");
    long long first = 0;
    {
      std::istringstream h(line);
      long long n = -1;
      internal::parse(h, n);
      if (n == 0)
        {
          // The nodes are in the .node file beside it.
          const std::string node_path = path.substr(0, path.rfind('.')) + ".node";
          internal::LineReader nodes(node_path);
          std::string header;
          nodes.require(header, "the node count");
          read_nodes(nodes, header, s, first);
        }
      else
        read_nodes(reader, line, s, first);
    }
    reader.require(line, "the facet list");
    std::istringstream fh(line);
    long long n_facets = -1, markers = 0;
    if (!internal::parse(fh, n_facets) || n_facets < 0)
      reader.fail("expected the facet count");
    internal::parse(fh, markers);
    const auto n = static_cast<long long>(s.points.size());
    for (long long f = 0; f < n_facets; ++f)
      {
        reader.require(line, "facet " + std::to_string(f) + " of " + std::to_string(n_facets));
        std::istringstream in(line);
        long long k = 0;
        if (!internal::parse(in, k) || k < 3)
          reader.fail("facet " + std::to_string(f) + ": expected a corner count of 3 or more");
        const std::vector<VertexId> polygon = internal::read_polygon(reader, in, f, k, first, n, "node");
        long long tag = 0;
        if (markers != 0)
          internal::parse(in, tag);
        std::string why;
        const auto triangles = triangulate_polygon(s.points, polygon, why);
        if (!triangles)
          reader.fail("facet " + std::to_string(f) + ": " + why);
        for (const auto &t : *triangles)
          {
            s.triangles.push_back(t);
            s.tags.push_back(static_cast<int>(tag));
            s.polygon_of.push_back(static_cast<std::uint32_t>(f));
          }
      }
    // Holes (optional at the end of a file); regions are not needed.
    if (reader.next(line))
      {
        std::istringstream hh(line);
        long long n_holes = 0;
        if (!internal::parse(hh, n_holes) || n_holes < 0)
          reader.fail("expected the hole count");
        for (long long i = 0; i < n_holes; ++i)
          {
            reader.require(line, "hole " + std::to_string(i));
            long long index = 0;
            s.holes.push_back(indexed_point(reader, line, "hole " + std::to_string(i), index));
          }
      }
    if (s.triangles.empty())
      reader.fail("no facets");
    return s;
  }
} // namespace intact
