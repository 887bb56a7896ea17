#include <intact/mesh/constraints.h>
#include <intact/mesh/find_simplex.h>
#include <intact/mesh/vertex_star.h>
#include <intact/recovery/relink_cavity.h>
#include <intact/recovery/remove_edge.h>
#include <intact/recovery/suppress_steiner_point.h>

#include "recovery/facet_plane.h"

#include <algorithm>
#include <map>
#include <set>

namespace intact
{
  namespace
  {
    using internal::FacetPlane;
    using Triangle = std::array<VertexId, 3>;

    /// The subfaces of one input triangle around the point, as a polygon.
    struct Fan
    {
      std::vector<std::array<VertexId, 2>> link_edges;
      std::vector<VertexId> polygon;
      bool open = false;
      std::vector<Triangle> triangles; // in the polygon's orientation
    };

    /// Orders the link edges into a path (edge point) or a cycle (face point).
    bool
    order_polygon(Fan &fan)
    {
      std::map<VertexId, std::vector<VertexId>> adjacent;
      for (const auto &e : fan.link_edges)
        {
          adjacent[e[0]].push_back(e[1]);
          adjacent[e[1]].push_back(e[0]);
        }
      VertexId start = adjacent.begin()->first;
      unsigned int n_ends = 0;
      for (const auto &[v, next] : adjacent)
        {
          if (next.size() > 2)
            return false;
          if (next.size() == 1 && n_ends++ == 0)
            start = v;
        }
      if (n_ends != 0 && n_ends != 2)
        return false;
      fan.open = n_ends == 2;
      fan.polygon.assign(1, start);
      VertexId previous = invalid_vertex, current = start;
      for (;;)
        {
          const auto &next = adjacent[current];
          const VertexId n = next[0] != previous ? next[0] : (next.size() > 1 ? next[1] : invalid_vertex);
          if (n == invalid_vertex || n == start)
            break;
          fan.polygon.push_back(n);
          previous = current;
          current = n;
        }
      return fan.polygon.size() == adjacent.size();
    }

    /// Ear clipping with exact 2D signs; ears whose diagonal is a mesh
    /// edge are not taken; among the others those whose diagonal reaches
    /// @p apex first (the equal-weight extra point, so that the polygon
    /// becomes a fan from it, as in the paper's Fig. 8b), then the roundest.
    bool
    triangulate_fan(TetMesh &mesh, const FacetPlane &plane, Fan &fan, std::vector<TetId> &scratch,
                    std::vector<std::array<VertexId, 2>> &blocking, const VertexId apex)
    {
      std::vector<VertexId> poly = fan.polygon;
      if (poly.size() < 3)
        return false;
      auto at = [&](VertexId v) { return mesh.point(v); };
      double area = 0;
      for (std::size_t i = 0; i < poly.size(); ++i)
        {
          const Point3 p = plane.project(at(poly[i])), q = plane.project(at(poly[(i + 1) % poly.size()]));
          area += p[0] * q[1] - p[1] * q[0];
        }
      const int orientation = area * plane.sign > 0 ? 1 : area * plane.sign < 0 ? -1 : 0;
      if (orientation == 0)
        return false;
      auto left = [&](VertexId a, VertexId b, VertexId c) { return orientation * plane.side2d(at(a), at(b), at(c)); };
      while (poly.size() > 3)
        {
          std::size_t best = poly.size();
          double best_quality = -1;
          for (std::size_t i = 0; i < poly.size(); ++i)
            {
              const VertexId a = poly[(i + poly.size() - 1) % poly.size()], b = poly[i], c = poly[(i + 1) % poly.size()];
              if (left(a, b, c) <= 0)
                continue;
              bool empty = true;
              for (const VertexId p : poly)
                if (p != a && p != b && p != c && left(a, b, p) >= 0 && left(b, c, p) >= 0 && left(c, a, p) >= 0)
                  empty = false;
              if (!empty)
                continue;
              if (find_edge_tet(mesh, a, c, scratch) != invalid_tet)
                {
                  blocking.push_back({a, c});
                  continue;
                }
              const Point3 pa = plane.project(at(a)), pb = plane.project(at(b)), pc = plane.project(at(c));
              auto sq = [](const Point3 &u, const Point3 &v) {
                return (u[0] - v[0]) * (u[0] - v[0]) + (u[1] - v[1]) * (u[1] - v[1]);
              };
              const double twice_area =
                std::abs((pb[0] - pa[0]) * (pc[1] - pa[1]) - (pc[0] - pa[0]) * (pb[1] - pa[1]));
              const double quality =
                twice_area / (sq(pa, pb) + sq(pb, pc) + sq(pc, pa)) + ((a == apex || c == apex) ? 1.0 : 0.0);
              if (quality > best_quality)
                best = i, best_quality = quality;
            }
          if (best == poly.size())
            return false;
          fan.triangles.push_back(
            {poly[(best + poly.size() - 1) % poly.size()], poly[best], poly[(best + 1) % poly.size()]});
          poly.erase(poly.begin() + std::ptrdiff_t(best));
        }
      if (left(poly[0], poly[1], poly[2]) <= 0)
        return false;
      fan.triangles.push_back({poly[0], poly[1], poly[2]});
      for (const auto &t : fan.triangles)
        if (find_face(mesh, t[0], t[1], t[2], scratch) != invalid_face)
          return false;
      return true;
    }

    /// Does the polygon run a -> b (cyclically)?
    int
    direction(const std::vector<VertexId> &polygon, const VertexId a, const VertexId b)
    {
      for (std::size_t i = 0; i < polygon.size(); ++i)
        if (polygon[i] == a)
          return polygon[(i + 1) % polygon.size()] == b ? 1 : polygon[(i + polygon.size() - 1) % polygon.size()] == b ? -1 : 0;
      return 0;
    }


    /// The star of a Steiner point taken apart: sectors, fans, and per
    /// sector its apex, region and the orientation of the fans it touches.
    struct StarParts
    {
      VertexId s;
      SteinerPoint info;
      std::vector<TetId> star;
      std::vector<int> sector;
      int n_sectors = 0;
      std::map<std::uint32_t, Fan> fans;
      std::vector<FaceKey> old_subfaces;
      VertexId u = invalid_vertex, w = invalid_vertex; // chain neighbours (edge points)
      std::vector<VertexId> apex;
      std::vector<int> region;
      std::vector<std::map<std::uint32_t, int>> sector_fans;
      unsigned int n_real = 0;
    };

    constexpr VertexId copy_base = invalid_vertex - 1;

    /// Sectors: the star cut by its constrained faces.
    void
    find_sectors(TetMesh &mesh, StarParts &p)
    {
      std::map<TetId, std::size_t> position;
      for (std::size_t i = 0; i < p.star.size(); ++i)
        position[p.star[i]] = i;
      p.sector.assign(p.star.size(), -1);
      for (std::size_t i = 0; i < p.star.size(); ++i)
        if (p.sector[i] < 0)
          {
            std::vector<std::size_t> stack{i};
            p.sector[i] = p.n_sectors;
            while (!stack.empty())
              {
                const TetId t = p.star[stack.back()];
                stack.pop_back();
                for (unsigned int f = 0; f < 4; ++f)
                  if (mesh.vertex(t, f) != p.s && !is_face_constrained(mesh, make_face(t, f)))
                    {
                      const std::size_t j = position.at(tet_of(mesh.neighbor(t, f)));
                      if (p.sector[j] < 0)
                        p.sector[j] = p.n_sectors, stack.push_back(j);
                    }
              }
            ++p.n_sectors;
          }
    }

    /// Fans: the subfaces at s, by input triangle, as polygons.  Returns why not, or "".
    std::string
    collect_fans(TetMesh &mesh, const BoundaryConstraints &bc, StarParts &p)
    {
      std::set<FaceKey> seen;
      for (const TetId t : p.star)
        for (unsigned int f = 0; f < 4; ++f)
          if (mesh.vertex(t, f) != p.s && is_face_constrained(mesh, make_face(t, f)))
            {
              const auto &fv = tet_numbering::face_vertex[f];
              const FaceKey key = make_face_key(mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2]));
              if (!seen.insert(key).second)
                continue;
              const auto it = bc.subfaces.find(key);
              if (it == bc.subfaces.end())
                return "a constrained face at it belongs to no input triangle";
              p.old_subfaces.push_back(key);
              std::array<VertexId, 2> e;
              unsigned int n = 0;
              for (const VertexId v : key)
                if (v != p.s)
                  e[n++] = v;
              p.fans[it->second].link_edges.push_back(e);
            }
      if (p.fans.empty())
        return "it is on no subface";
      for (auto &[facet, fan] : p.fans)
        {
          if (!order_polygon(fan))
            return "its subfaces on triangle " + std::to_string(facet) + " do not form a disc";
          if (fan.open != (p.info.kind == SteinerKind::edge))
            return "its subfaces on triangle " + std::to_string(facet) + " do not match its kind";
        }
      return "";
    }

    /// Per sector: its apex (s, a copy of s, or the infinite vertex), its
    /// region, and how each fan it touches is oriented towards it.
    std::string
    orient_sectors(TetMesh &mesh, const BoundaryConstraints &bc, const std::vector<int> &tet_region, StarParts &p)
    {
      p.apex.assign(p.n_sectors, invalid_vertex);
      p.region.assign(p.n_sectors, 0);
      p.sector_fans.assign(p.n_sectors, {});
      for (std::size_t i = 0; i < p.star.size(); ++i)
        {
          const TetId t = p.star[i];
          const int k = p.sector[i];
          if (p.apex[k] == invalid_vertex)
            {
              p.apex[k] = mesh.is_ghost(t) ? infinite_vertex : p.n_real == 0 ? p.s : copy_base - p.n_real;
              p.n_real += !mesh.is_ghost(t);
              p.region[k] = t < tet_region.size() ? tet_region[t] : 0;
            }
          if (mesh.is_ghost(t) != (p.apex[k] == infinite_vertex))
            return "a sector of its star mixes ghost and real tets";
          for (unsigned int f = 0; f < 4; ++f)
            if (mesh.vertex(t, f) != p.s && is_face_constrained(mesh, make_face(t, f)))
              {
                const auto &fv = tet_numbering::face_vertex[f];
                Triangle face{mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2])};
                while (face[0] != p.s)
                  std::rotate(face.begin(), face.begin() + 1, face.end());
                const std::uint32_t facet = bc.subfaces.at(make_face_key(face[0], face[1], face[2]));
                const int d = direction(p.fans[facet].polygon, face[1], face[2]);
                if (d == 0 || (p.sector_fans[k].count(facet) && p.sector_fans[k][facet] != d))
                  return "its subfaces on triangle " + std::to_string(facet) + " are not consistently oriented";
                p.sector_fans[k][facet] = d;
              }
        }
      return "";
    }

    /// The new tets: real sectors keep theirs (apex for s), every sector
    /// gets one tet per new subface it faces.
    void
    build_tets(TetMesh &mesh, const StarParts &p, std::vector<std::array<VertexId, 4>> &tets, std::vector<int> &regions)
    {
      for (std::size_t i = 0; i < p.star.size(); ++i)
        if (!mesh.is_ghost(p.star[i]))
          {
            auto v = mesh.tet(p.star[i]);
            for (auto &x : v)
              if (x == p.s)
                x = p.apex[p.sector[i]];
            tets.push_back(v);
            regions.push_back(p.region[p.sector[i]]);
          }
      for (int k = 0; k < p.n_sectors; ++k)
        for (const auto &[facet, d] : p.sector_fans[k])
          for (const auto &t : p.fans.at(facet).triangles)
            {
              tets.push_back(d > 0 ? std::array<VertexId, 4>{t[0], t[1], t[2], p.apex[k]}
                                   : std::array<VertexId, 4>{t[0], t[2], t[1], p.apex[k]});
              regions.push_back(p.region[k]);
            }
    }

    /// Replaces the star by @p tets (copies of s made now), moves the
    /// constraints over and updates the ledger.
    std::vector<VertexId>
    commit(TetMesh &mesh, BoundaryConstraints &bc, std::vector<int> &tet_region, const StarParts &p,
           std::vector<std::array<VertexId, 4>> &tets, const std::vector<int> &regions)
    {
      std::vector<FaceRef> outside;
      std::vector<FaceKey> constrained_faces;
      std::vector<std::array<VertexId, 2>> constrained_edges;
      record_cavity(mesh, p.star, outside, constrained_faces, constrained_edges);
      std::vector<VertexId> copies;
      for (unsigned int c = 1; c < p.n_real; ++c)
        copies.push_back(mesh.add_vertex(mesh.point(p.s)));
      for (auto &t : tets)
        for (auto &x : t)
          if (x != infinite_vertex && x >= copy_base - p.n_real && x < copy_base)
            x = copies[copy_base - x - 1];
      auto has_s = [&](const auto &k) { return std::find(k.begin(), k.end(), p.s) != k.end(); };
      std::erase_if(constrained_faces, has_s);
      std::erase_if(constrained_edges, has_s);
      for (const auto &[facet, fan] : p.fans)
        for (const auto &t : fan.triangles)
          constrained_faces.push_back(make_face_key(t[0], t[1], t[2]));
      if (p.info.kind == SteinerKind::edge)
        constrained_edges.push_back({std::min(p.u, p.w), std::max(p.u, p.w)});
      for (const TetId t : p.star)
        mesh.delete_tet(t);
      std::vector<TetId> created;
      for (std::size_t i = 0; i < tets.size(); ++i)
        {
          created.push_back(mesh.create_tet(tets[i][0], tets[i][1], tets[i][2], tets[i][3]));
          if (tet_region.size() < mesh.n_tet_slots())
            tet_region.resize(mesh.n_tet_slots(), 0);
          tet_region[created.back()] = regions[i];
        }
      relink_cavity(mesh, created, outside, constrained_faces, constrained_edges);
      for (const FaceKey &k : p.old_subfaces)
        bc.subfaces.erase(k);
      for (const auto &[facet, fan] : p.fans)
        for (const auto &t : fan.triangles)
          bc.subfaces[make_face_key(t[0], t[1], t[2])] = facet;
      if (p.info.kind == SteinerKind::edge)
        bc.remove_from_chain(p.info.host, p.s);
      else
        std::erase(bc.facet_steiner[p.info.host], p.s);
      bc.steiner[bc.steiner_of_vertex.at(p.s)].state = SteinerState::suppressed;
      for (const VertexId c : copies)
        bc.steiner[bc.add_steiner(c, p.info.kind, p.info.host)].state = SteinerState::suppressed;
      return copies;
    }
  } // namespace

  Suppression
  suppress_steiner_point(TetMesh &mesh, BoundaryConstraints &bc, const SurfaceMesh &surface, const VertexId s,
                         std::vector<int> &tet_region, const unsigned int depth)
  {
    Suppression result;
    auto fail = [&](const std::string &why) {
      result.reason = "Steiner point " + std::to_string(s) + ": " + why;
      return result;
    };
    if (depth > 8)
      return fail("edges keep blocking the polygon around it");
    StarParts p;
    p.s = s;
    p.info = bc.steiner[bc.steiner_of_vertex.at(s)];
    collect_vertex_star(mesh, s, p.star);
    find_sectors(mesh, p);
    if (const std::string why = collect_fans(mesh, bc, p); !why.empty())
      return fail(why);
    std::vector<TetId> scratch;
    for (auto &[facet, fan] : p.fans)
      {
        const auto &tri = surface.triangles[facet];
        const FacetPlane plane(surface.points[tri[0]], surface.points[tri[1]], surface.points[tri[2]]);
        std::vector<std::array<VertexId, 2>> blocking;
        VertexId apex = invalid_vertex;
        for (const VertexId v : fan.polygon)
          if (const auto it = bc.steiner_of_vertex.find(v);
              it != bc.steiner_of_vertex.end() && bc.steiner[it->second].kind == SteinerKind::extra &&
              bc.steiner[it->second].state == SteinerState::on_boundary)
            apex = v;
        if (triangulate_fan(mesh, plane, fan, scratch, blocking, apex))
          continue;
        // The diagonals it needs are edges through the domain: remove one
        // by a flip (never a constrained one) and start again.
        for (const auto &e : blocking)
          if (const TetId t = find_edge_tet(mesh, e[0], e[1], scratch);
              t != invalid_tet &&
              remove_edge(mesh, t, local_edge(mesh.local_index(t, e[0]), mesh.local_index(t, e[1])), -1.0, 32, true)
                  .status ==
                FlipStatus::done)
            return suppress_steiner_point(mesh, bc, surface, s, tet_region, depth + 1);
        return fail("the polygon around it on triangle " + std::to_string(facet) +
                    " has no triangulation without an existing edge");
      }
    if (p.info.kind == SteinerKind::edge)
      {
        p.u = p.fans.begin()->second.polygon.front();
        p.w = p.fans.begin()->second.polygon.back();
        for (const auto &[facet, fan] : p.fans)
          if (std::minmax(fan.polygon.front(), fan.polygon.back()) != std::minmax(p.u, p.w))
            return fail("its subfaces do not share its two chain neighbours");
        if (find_edge_tet(mesh, p.u, p.w, scratch) != invalid_tet)
          return fail("the edge between its chain neighbours exists already");
      }
    if (const std::string why = orient_sectors(mesh, bc, tet_region, p); !why.empty())
      return fail(why);
    std::vector<std::array<VertexId, 4>> tets;
    std::vector<int> regions;
    build_tets(mesh, p, tets, regions);
    // Every face must pair up, with another new tet or with the outside.
    {
      std::vector<FaceRef> outside;
      std::vector<FaceKey> faces;
      std::vector<std::array<VertexId, 2>> edges;
      record_cavity(mesh, p.star, outside, faces, edges);
      if (!cavity_pairs_up(mesh, tets, outside))
        return fail("the rebuilt star would not be a manifold");
    }
    const std::vector<VertexId> copies = commit(mesh, bc, tet_region, p, tets, regions);
    result.points.push_back(s);
    result.points.insert(result.points.end(), copies.begin(), copies.end());
    result.done = true;
    return result;
  }
} // namespace intact
