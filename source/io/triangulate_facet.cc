#include <intact/base/exceptions.h>
#include <intact/geometry/predicates.h>
#include <intact/geometry/projection.h>
#include <intact/io/triangulate_facet.h>

#include "io/facet_projection.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <map>
#include <set>

namespace intact
{
  namespace
  {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
    /// The input id of a triangulation vertex.
    struct VertexInfo
    {
      VertexId id = invalid_vertex;
    };
    /// What the flood made of a face.
    enum class Side : int
    {
      unknown,
      outside,
      hole
    };
    /// Face data, value-initialised (CGAL default-initialises its info).
    struct FaceInfo
    {
      Side side = Side::unknown;
    };
    using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
    using Fb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel, CGAL::Constrained_triangulation_face_base_2<Kernel>>;
    using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
    // Constraints that cross are refused, never split: splitting would add vertices.
    using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_tag>;

    /// Marks @p side on every face reachable from @p start across unconstrained edges.
    void
    flood(Cdt::Face_handle start, const Side side)
    {
      std::vector<Cdt::Face_handle> stack{start};
      start->info().side = side;
      while (!stack.empty())
        {
          const Cdt::Face_handle f = stack.back();
          stack.pop_back();
          for (int i = 0; i < 3; ++i)
            {
              const Cdt::Face_handle g = f->neighbor(i);
              if (!f->is_constrained(i) && g->info().side == Side::unknown)
                {
                  g->info().side = side;
                  stack.push_back(g);
                }
            }
        }
    }

    /// The edges of every loop and segment, once each (loops of one facet may share edges).
    std::vector<std::array<VertexId, 2>>
    facet_edges(const std::vector<std::vector<VertexId>> &polygons)
    {
      std::set<std::pair<VertexId, VertexId>> seen;
      std::vector<std::array<VertexId, 2>> edges;
      for (const auto &polygon : polygons)
        {
          const std::size_t k = polygon.size();
          for (std::size_t i = 0; k >= 2 && i < (k == 2 ? 1 : k); ++i)
            {
              const VertexId a = polygon[i], b = polygon[(i + 1) % k];
              if (seen.insert({std::min(a, b), std::max(a, b)}).second)
                edges.push_back({a, b});
            }
        }
      return edges;
    }

    /// Inserts the corners; false if two distinct ids fall on one point of the plane.
    bool
    insert_corners(Cdt &cdt, const std::vector<Point3> &points, const std::vector<VertexId> &corners, const int drop,
                   std::map<VertexId, Cdt::Vertex_handle> &handle, std::string &why_not)
    {
      for (const VertexId v : corners)
        {
          const Point3 q = drop_coordinate(points[v], static_cast<unsigned int>(drop));
          const Cdt::Vertex_handle h = cdt.insert(Kernel::Point_2(q[0], q[1]));
          if (h->info().id != invalid_vertex && h->info().id != v)
            {
              why_not = "vertices " + std::to_string(h->info().id) + " and " + std::to_string(v) +
                        " fall on one point of the facet's plane";
              return false;
            }
          h->info().id = v;
          handle[v] = h;
        }
      return true;
    }

    /// Floods from the hole points; false if one lies on an edge, a vertex or outside the facet.
    bool
    flood_holes(Cdt &cdt, const std::vector<Point3> &holes, const int drop, std::string &why_not)
    {
      for (std::size_t h = 0; h < holes.size(); ++h)
        {
          const Point3 q = drop_coordinate(holes[h], static_cast<unsigned int>(drop));
          Cdt::Locate_type type;
          int i = 0;
          const Cdt::Face_handle f = cdt.locate(Kernel::Point_2(q[0], q[1]), type, i);
          const std::string name = "hole point " + std::to_string(h) + " at " + to_string(holes[h]);
          if (type == Cdt::VERTEX || (type == Cdt::EDGE && f->is_constrained(i)))
            {
              why_not = name + " lies on an edge of the facet";
              return false;
            }
          if (type != Cdt::FACE && type != Cdt::EDGE)
            {
              why_not = name + " lies outside the facet";
              return false;
            }
          if (f->info().side == Side::outside)
            {
              why_not = name + " lies outside the facet";
              return false;
            }
          if (f->info().side == Side::unknown)
            flood(f, Side::hole);
        }
      return true;
    }

    /// +1 or -1: the sense of the first closed loop in the projection (its lowest corner).
    int
    first_loop_sense(const std::vector<Point3> &points, const std::vector<std::vector<VertexId>> &loops, const int drop)
    {
      const auto &loop = loops.front();
      const std::size_t n = loop.size();
      auto flat = [&](std::size_t i) { return drop_coordinate(points[loop[i % n]], static_cast<unsigned int>(drop)); };
      std::size_t low = 0;
      for (std::size_t i = 1; i < n; ++i)
        if (lexicographically_less(flat(i), flat(low)))
          low = i;
      return orient2d(flat(low + n - 1), flat(low), flat(low + 1)) < 0 ? -1 : 1;
    }

    std::optional<std::vector<std::array<VertexId, 3>>>
    triangulate_checked(const std::vector<Point3> &points, const std::vector<std::vector<VertexId>> &polygons,
                        const std::vector<Point3> &holes, std::string &why_not)
    {
      std::vector<std::vector<VertexId>> loops;
      std::vector<VertexId> corners;
      std::set<VertexId> seen;
      for (std::size_t p = 0; p < polygons.size(); ++p)
        {
          const auto &polygon = polygons[p];
          std::set<VertexId> own(polygon.begin(), polygon.end());
          if (own.size() != polygon.size())
            {
              why_not = "polygon " + std::to_string(p) + " repeats a corner";
              return std::nullopt;
            }
          if (polygon.size() >= 3)
            loops.push_back(polygon);
          for (const VertexId v : polygon)
            if (seen.insert(v).second)
              corners.push_back(v);
        }
      if (loops.empty())
        {
          why_not = "the facet has no polygon of three or more corners";
          return std::nullopt;
        }
      const int drop = internal::facet_projection(points, loops, corners, why_not);
      if (drop < 0)
        return std::nullopt;
      Cdt cdt;
      std::map<VertexId, Cdt::Vertex_handle> handle;
      if (!insert_corners(cdt, points, corners, drop, handle, why_not))
        return std::nullopt;
      if (cdt.dimension() < 2)
        {
          why_not = "the facet's corners are collinear";
          return std::nullopt;
        }
      const auto edges = facet_edges(polygons);
      for (const auto &[a, b] : edges)
        {
          try
            {
              cdt.insert_constraint(handle[a], handle[b]);
            }
          catch (const Cdt::Intersection_of_constraints_exception &)
            {
              why_not = "edge " + std::to_string(a) + "-" + std::to_string(b) + " crosses another edge of the facet";
              return std::nullopt;
            }
          // A corner inside the segment splits it: that would not be the input edge.
          if (!cdt.is_edge(handle[a], handle[b]))
            {
              why_not = "edge " + std::to_string(a) + "-" + std::to_string(b) + " passes through another vertex of the facet";
              return std::nullopt;
            }
        }
      flood(cdt.infinite_face(), Side::outside);
      if (!flood_holes(cdt, holes, drop, why_not))
        return std::nullopt;

      const bool reverse = first_loop_sense(points, loops, drop) < 0;
      std::vector<std::array<VertexId, 3>> triangles;
      std::set<VertexId> used;
      for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
        if (f->info().side == Side::unknown)
          {
            std::array<VertexId, 3> t{f->vertex(0)->info().id, f->vertex(1)->info().id, f->vertex(2)->info().id};
            if (reverse)
              std::swap(t[1], t[2]);
            std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
            triangles.push_back(t);
            used.insert(t.begin(), t.end());
          }
      for (const VertexId v : corners)
        if (!used.count(v))
          {
            why_not = "vertex " + std::to_string(v) + " is outside the facet or inside one of its holes";
            return std::nullopt;
          }
      std::sort(triangles.begin(), triangles.end());
      return triangles;
    }
  } // namespace

  std::optional<std::vector<std::array<VertexId, 3>>>
  triangulate_facet(const std::vector<Point3> &points, const std::vector<std::vector<VertexId>> &polygons,
                    const std::vector<Point3> &holes, std::string &why_not)
  {
    // The checks above keep CGAL's preconditions; should one still fail
    // on some input, the reader reports it instead of aborting.
    try
      {
        return triangulate_checked(points, polygons, holes, why_not);
      }
    catch (const CGAL::Failure_exception &e)
      {
        why_not = std::string("the facet cannot be triangulated (") + e.what() + ")";
        return std::nullopt;
      }
  }
} // namespace intact
