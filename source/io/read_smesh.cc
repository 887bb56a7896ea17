#include <intact/io/read_smesh.h>
#include <intact/io/triangulate_facet.h>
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

    /// The node list, from the file or, for a count of 0, from the .node file beside it.
    long long
    read_node_list(internal::LineReader &reader, const std::string &path, SurfaceMesh &s)
    {
      std::string line;
      reader.require(line, "the node list");
      long long first = 0, n = -1;
      std::istringstream h(line);
      internal::parse(h, n);
      if (n != 0)
        {
          read_nodes(reader, line, s, first);
          return first;
        }
      internal::LineReader nodes(path.substr(0, path.rfind('.')) + ".node");
      std::string header;
      nodes.require(header, "the node count");
      read_nodes(nodes, header, s, first);
      return first;
    }

    /// Triangulates @p polygon of facet @p f into @p s.
    void
    add_polygon(const internal::LineReader &reader, SurfaceMesh &s, const std::vector<VertexId> &polygon,
                const long long f, const long long tag)
    {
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

    /// The optional hole list at the end, then the optional region list
    /// ("index x y z id [volume]"; the id names the region, name_regions.h).
    void
    read_holes_and_regions(internal::LineReader &reader, SurfaceMesh &s)
    {
      std::string line;
      for (const std::string what : {"hole", "region"})
        {
          if (!reader.next(line))
            return;
          std::istringstream head(line);
          long long n = 0;
          if (!internal::parse(head, n) || n < 0)
            reader.fail("expected the " + what + " count");
          for (long long i = 0; i < n; ++i)
            {
              const std::string name = what + " " + std::to_string(i);
              reader.require(line, name);
              long long index = 0;
              const Point3 p = indexed_point(reader, line, name, index);
              if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
                reader.fail(name + " has a non-finite coordinate " + to_string(p));
              if (what == "hole")
                {
                  s.holes.push_back(p);
                  continue;
                }
              std::istringstream in(line);
              std::string skip;
              for (int k = 0; k < 4; ++k)
                in >> skip;
              double id = 0;
              if (!internal::parse(in, id) || !(id >= 1 && id <= 1e9) || id != std::floor(id))
                reader.fail(name + ": expected its region id, a whole number from 1 (TetGen's region attribute)");
              s.regions.push_back({p, static_cast<int>(id)});
            }
        }
    }

    /// "count markers" of the facet list.
    long long
    facet_count(internal::LineReader &reader, long long &markers)
    {
      std::string line;
      reader.require(line, "the facet list");
      std::istringstream fh(line);
      long long n_facets = -1;
      if (!internal::parse(fh, n_facets) || n_facets < 0)
        reader.fail("expected the facet count");
      internal::parse(fh, markers);
      return n_facets;
    }

    /// The frame both TetGen formats share: nodes, the facet list (each
    /// facet read by @p read_facet), holes.
    template <typename ReadFacet>
    SurfaceMesh
    read_plc(const std::string &path, const ReadFacet &read_facet)
    {
      internal::LineReader reader(path);
      SurfaceMesh s;
      const long long first = read_node_list(reader, path, s);
      long long markers = 0;
      const long long n_facets = facet_count(reader, markers);
      for (long long f = 0; f < n_facets; ++f)
        read_facet(reader, s, f, n_facets, first, markers != 0);
      read_holes_and_regions(reader, s);
      if (s.triangles.empty())
        reader.fail("no facets");
      return s;
    }
  } // namespace

  SurfaceMesh
  read_smesh(const std::string &path)
  {
    return read_plc(path, [](internal::LineReader &reader, SurfaceMesh &s, const long long f, const long long n_facets,
                             const long long first, const bool markers) {
      std::string line;
      reader.require(line, "facet " + std::to_string(f) + " of " + std::to_string(n_facets));
      std::istringstream in(line);
      long long k = 0;
      if (!internal::parse(in, k) || k < 3)
        reader.fail("facet " + std::to_string(f) + ": expected a corner count of 3 or more");
      const auto n = static_cast<long long>(s.points.size());
      const std::vector<VertexId> polygon = internal::read_polygon(reader, in, f, k, first, n, "node");
      long long tag = 0;
      if (markers)
        internal::parse(in, tag);
      add_polygon(reader, s, polygon, f, tag);
    });
  }

  SurfaceMesh
  read_poly(const std::string &path)
  {
    return read_plc(path, [](internal::LineReader &reader, SurfaceMesh &s, const long long f, const long long n_facets,
                             const long long first, const bool markers) {
      const std::string what = "facet " + std::to_string(f) + " of " + std::to_string(n_facets);
      std::string line;
      reader.require(line, what);
      std::istringstream head(line);
      long long n_polygons = 0, n_holes = 0, tag = 0;
      if (!internal::parse(head, n_polygons) || n_polygons < 1)
        reader.fail(what + ": expected its polygon count");
      internal::parse(head, n_holes);
      if (markers)
        internal::parse(head, tag);
      if (n_holes < 0)
        reader.fail(what + ": expected its hole count");
      const auto n = static_cast<long long>(s.points.size());
      std::vector<std::vector<VertexId>> polygons;
      for (long long p = 0; p < n_polygons; ++p)
        {
          reader.require(line, what + ", polygon " + std::to_string(p));
          std::istringstream in(line);
          long long k = 0;
          if (!internal::parse(in, k) || k < 1)
            reader.fail(what + ", polygon " + std::to_string(p) + ": expected its corner count");
          polygons.push_back(internal::read_polygon(reader, in, f, k, first, n, "node"));
        }
      std::vector<Point3> holes;
      for (long long h = 0; h < n_holes; ++h)
        {
          const std::string name = what + ", hole " + std::to_string(h);
          reader.require(line, name);
          long long index = 0;
          holes.push_back(indexed_point(reader, line, name, index));
        }
      // One closed polygon is the common case, and ear clipping keeps its
      // triangulation as OFF and .smesh make it; anything else is a facet
      // of several pieces (TetGen's semantics, triangulate_facet()).
      if (polygons.size() == 1 && holes.empty() && polygons[0].size() >= 3)
        {
          add_polygon(reader, s, polygons[0], f, tag);
          return;
        }
      std::string why;
      const auto triangles = triangulate_facet(s.points, polygons, holes, why);
      if (!triangles)
        reader.fail(what + ": " + why);
      for (const auto &t : *triangles)
        {
          s.triangles.push_back(t);
          s.tags.push_back(static_cast<int>(tag));
          s.polygon_of.push_back(static_cast<std::uint32_t>(f));
        }
    });
  }
} // namespace intact
