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
    /// edge are not taken; among the others the roundest first.
    bool
    triangulate_fan(TetMesh &mesh, const FacetPlane &plane, Fan &fan, std::vector<TetId> &scratch,
                    std::vector<std::array<VertexId, 2>> &blocking)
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
              const double quality = twice_area / (sq(pa, pb) + sq(pb, pc) + sq(pc, pa));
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

  } // namespace

  Suppression
  suppress_steiner_point(TetMesh &mesh, BoundaryConstraints &bc, const SurfaceMesh &surface, const VertexId s,
                         std::vector<int> &tet_region, const unsigned int depth)
  {
    Suppression result;
    if (depth > 8)
      {
        result.reason = "Steiner point " + std::to_string(s) + ": edges keep blocking the polygon around it";
        return result;
      }
    auto fail = [&](std::string why) {
      result.reason = "Steiner point " + std::to_string(s) + ": " + why;
      return result;
    };
    const SteinerPoint info = bc.steiner[bc.steiner_of_vertex.at(s)];
    std::vector<TetId> star, scratch;
    collect_vertex_star(mesh, s, star);
    std::map<TetId, std::size_t> position;
    for (std::size_t i = 0; i < star.size(); ++i)
      position[star[i]] = i;

    // Sectors: the star cut by its constrained faces.
    std::vector<int> sector(star.size(), -1);
    int n_sectors = 0;
    for (std::size_t i = 0; i < star.size(); ++i)
      if (sector[i] < 0)
        {
          std::vector<std::size_t> stack{i};
          sector[i] = n_sectors;
          while (!stack.empty())
            {
              const TetId t = star[stack.back()];
              stack.pop_back();
              for (unsigned int f = 0; f < 4; ++f)
                if (mesh.vertex(t, f) != s && !is_face_constrained(mesh, make_face(t, f)))
                  {
                    const std::size_t j = position.at(tet_of(mesh.neighbor(t, f)));
                    if (sector[j] < 0)
                      sector[j] = n_sectors, stack.push_back(j);
                  }
            }
          ++n_sectors;
        }

    // Fans: the subfaces at s, by input triangle.
    std::map<std::uint32_t, Fan> fans;
    std::set<FaceKey> seen;
    std::vector<FaceKey> old_subfaces;
    for (const TetId t : star)
      for (unsigned int f = 0; f < 4; ++f)
        if (mesh.vertex(t, f) != s && is_face_constrained(mesh, make_face(t, f)))
          {
            const auto &fv = tet_numbering::face_vertex[f];
            const FaceKey key = make_face_key(mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2]));
            if (!seen.insert(key).second)
              continue;
            const auto it = bc.subfaces.find(key);
            if (it == bc.subfaces.end())
              return fail("a constrained face at it belongs to no input triangle");
            old_subfaces.push_back(key);
            std::array<VertexId, 2> e;
            unsigned int n = 0;
            for (const VertexId v : key)
              if (v != s)
                e[n++] = v;
            fans[it->second].link_edges.push_back(e);
          }
    if (fans.empty())
      return fail("it is on no subface");
    for (auto &[facet, fan] : fans)
      {
        const auto &tri = surface.triangles[facet];
        const FacetPlane plane(surface.points[tri[0]], surface.points[tri[1]], surface.points[tri[2]]);
        if (!order_polygon(fan))
          return fail("its subfaces on triangle " + std::to_string(facet) + " do not form a disc");
        if (fan.open != (info.kind == SteinerKind::edge))
          return fail("its subfaces on triangle " + std::to_string(facet) + " do not match its kind");
        std::vector<std::array<VertexId, 2>> blocking;
        if (!triangulate_fan(mesh, plane, fan, scratch, blocking))
          {
            // The diagonals it needs are edges through the domain: remove
            // one by a flip (never a constrained one) and start again.
            for (const auto &e : blocking)
              if (const TetId t = find_edge_tet(mesh, e[0], e[1], scratch);
                  t != invalid_tet &&
                  remove_edge(mesh, t, local_edge(mesh.local_index(t, e[0]), mesh.local_index(t, e[1])), -1.0, 32)
                      .status == FlipStatus::done)
                return suppress_steiner_point(mesh, bc, surface, s, tet_region, depth + 1);
            return fail("the polygon around it on triangle " + std::to_string(facet) +
                        " has no triangulation without an existing edge");
          }
      }
    VertexId u = invalid_vertex, w = invalid_vertex;
    if (info.kind == SteinerKind::edge)
      {
        u = fans.begin()->second.polygon.front();
        w = fans.begin()->second.polygon.back();
        for (const auto &[facet, fan] : fans)
          if (std::minmax(fan.polygon.front(), fan.polygon.back()) != std::minmax(u, w))
            return fail("its subfaces do not share its two chain neighbours");
        if (find_edge_tet(mesh, u, w, scratch) != invalid_tet)
          return fail("the edge between its chain neighbours exists already");
      }

    // Per sector: its apex, and the orientation of each fan it touches.
    const VertexId copy_base = invalid_vertex - 1;
    std::vector<VertexId> apex(n_sectors, invalid_vertex);
    std::vector<int> region(n_sectors, 0);
    std::vector<std::map<std::uint32_t, int>> sector_fans(n_sectors);
    unsigned int n_real = 0;
    for (std::size_t i = 0; i < star.size(); ++i)
      {
        const TetId t = star[i];
        const int k = sector[i];
        if (apex[k] == invalid_vertex)
          {
            apex[k] = mesh.is_ghost(t) ? infinite_vertex : n_real == 0 ? s : copy_base - n_real;
            n_real += !mesh.is_ghost(t);
            region[k] = t < tet_region.size() ? tet_region[t] : 0;
          }
        if (mesh.is_ghost(t) != (apex[k] == infinite_vertex))
          return fail("a sector of its star mixes ghost and real tets");
        for (unsigned int f = 0; f < 4; ++f)
          if (mesh.vertex(t, f) != s && is_face_constrained(mesh, make_face(t, f)))
            {
              const auto &fv = tet_numbering::face_vertex[f];
              Triangle face{mesh.vertex(t, fv[0]), mesh.vertex(t, fv[1]), mesh.vertex(t, fv[2])};
              while (face[0] != s)
                std::rotate(face.begin(), face.begin() + 1, face.end());
              const std::uint32_t facet = bc.subfaces.at(make_face_key(face[0], face[1], face[2]));
              const int d = direction(fans[facet].polygon, face[1], face[2]);
              if (d == 0 || (sector_fans[k].count(facet) && sector_fans[k][facet] != d))
                return fail("its subfaces on triangle " + std::to_string(facet) + " are not consistently oriented");
              sector_fans[k][facet] = d;
            }
      }

    // The new tets: real sectors keep theirs (apex for s), every sector gets
    // one tet per new subface it faces.
    std::vector<std::array<VertexId, 4>> new_tets;
    std::vector<int> new_region;
    for (std::size_t i = 0; i < star.size(); ++i)
      if (!mesh.is_ghost(star[i]))
        {
          auto v = mesh.tet(star[i]);
          for (auto &x : v)
            if (x == s)
              x = apex[sector[i]];
          new_tets.push_back(v);
          new_region.push_back(region[sector[i]]);
        }
    for (int k = 0; k < n_sectors; ++k)
      for (const auto &[facet, d] : sector_fans[k])
        for (const auto &t : fans[facet].triangles)
          {
            new_tets.push_back(d > 0 ? std::array<VertexId, 4>{t[0], t[1], t[2], apex[k]}
                                     : std::array<VertexId, 4>{t[0], t[2], t[1], apex[k]});
            new_region.push_back(region[k]);
          }

    // Every face must pair up: with another new tet or with the outside.
    std::vector<FaceRef> outside;
    std::vector<FaceKey> constrained_faces;
    std::vector<std::array<VertexId, 2>> constrained_edges;
    record_cavity(mesh, star, outside, constrained_faces, constrained_edges);
    if (!cavity_pairs_up(mesh, new_tets, outside))
      return fail("the rebuilt star would not be a manifold");

    // Commit.
    std::vector<VertexId> copies;
    for (unsigned int c = 1; c < n_real; ++c)
      copies.push_back(mesh.add_vertex(mesh.point(s)));
    for (auto &t : new_tets)
      for (auto &x : t)
        if (x != infinite_vertex && x >= copy_base - n_real && x < copy_base)
          x = copies[copy_base - x - 1];
    auto has_s = [&](const auto &k) { return std::find(k.begin(), k.end(), s) != k.end(); };
    std::erase_if(constrained_faces, has_s);
    std::erase_if(constrained_edges, has_s);
    for (const auto &[facet, fan] : fans)
      for (const auto &t : fan.triangles)
        constrained_faces.push_back(make_face_key(t[0], t[1], t[2]));
    if (info.kind == SteinerKind::edge)
      constrained_edges.push_back({std::min(u, w), std::max(u, w)});
    for (const TetId t : star)
      mesh.delete_tet(t);
    std::vector<TetId> created;
    for (std::size_t i = 0; i < new_tets.size(); ++i)
      {
        const auto &v = new_tets[i];
        created.push_back(mesh.create_tet(v[0], v[1], v[2], v[3]));
        if (tet_region.size() < mesh.n_tet_slots())
          tet_region.resize(mesh.n_tet_slots(), 0);
        tet_region[created.back()] = new_region[i];
      }
    relink_cavity(mesh, created, outside, constrained_faces, constrained_edges);

    // The ledger.
    for (const FaceKey &k : old_subfaces)
      bc.subfaces.erase(k);
    for (const auto &[facet, fan] : fans)
      for (const auto &t : fan.triangles)
        bc.subfaces[make_face_key(t[0], t[1], t[2])] = facet;
    if (info.kind == SteinerKind::edge)
      std::erase(bc.chains[info.host], s);
    else
      std::erase(bc.facet_steiner[info.host], s);
    bc.steiner[bc.steiner_of_vertex.at(s)].state = SteinerState::suppressed;
    result.points.push_back(s);
    for (const VertexId c : copies)
      {
        bc.steiner[bc.add_steiner(c, info.kind, info.host)].state = SteinerState::suppressed;
        result.points.push_back(c);
      }
    result.done = true;
    return result;
  }
} // namespace intact
