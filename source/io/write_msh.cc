#include <intact/base/exceptions.h>
#include <intact/io/write_atomically.h>
#include <intact/io/write_msh.h>
#include <intact/io/write_vtu.h>
#include <intact/recovery/boundary_constraints.h>
#include <intact/recovery/triangle_index.h>

#include <algorithm>
#include <charconv>
#include <tuple>
#include <map>

namespace intact
{
  namespace
  {
    /**
     * Per input triangle: the regions of the tets on its two sides (0 =
     * none).  A TriangleIndex finds each face of each tet; a hash map of
     * the triangles was a quarter of writing hammer.obj's mesh (perf).
     */
    std::vector<std::array<int, 2>>
    triangle_sides(const VolumeMesh &volume, const SurfaceMesh &surface)
    {
      const TriangleIndex index(surface);
      std::vector<std::array<int, 2>> sides(surface.triangles.size(), {0, 0});
      for (std::size_t i = 0; i < volume.tets.size(); ++i)
        for (const auto &fv : tet_numbering::face_vertex)
          {
            const auto &t = volume.tets[i];
            if (const std::int64_t k = index.find(make_face_key(t[fv[0]], t[fv[1]], t[fv[2]])); k >= 0)
              sides[k][sides[k][0] != 0] = volume.regions[i];
          }
      return sides;
    }

    /// A surface entity of the output: an input tag, and whether its
    /// triangles lie between two regions (an interface) or on the boundary.
    struct Group
    {
      int tag;
      bool interface;
      auto operator<=>(const Group &) const = default;
    };

    /// A physical group's name: the input's name for it, else none.
    const std::string *
    name_of(const std::map<int, std::string> &names, const int tag)
    {
      const auto it = names.find(tag);
      return it == names.end() ? nullptr : &it->second;
    }

    /// @p text quoted for a $PhysicalNames line (no quote or line break inside).
    std::string
    msh_name(const std::string &text)
    {
      std::string s = "\"";
      for (const char c : text)
        s.push_back(c == '"' || c == '\n' || c == '\r' ? '_' : c);
      return s + "\"";
    }
    /**
     * Numbers to text through std::to_chars, buffered: the node and element
     * lists are most of a mesh file, and iostream formatting was most of
     * the time to write one.  Doubles get the shortest text that reads
     * back to the same value (as exact as 17 digits, and shorter).
     */
    class NumberText
    {
    public:
      explicit NumberText(std::ostream &out)
        : out(out)
      {}
      ~NumberText()
      {
        flush();
      }
      NumberText &
      operator<<(const std::uint64_t x)
      {
        return put(x);
      }
      NumberText &
      operator<<(const std::int64_t x)
      {
        return put(x);
      }
      NumberText &
      operator<<(const double x)
      {
        return put(x);
      }
      NumberText &
      operator<<(const char c)
      {
        buffer.push_back(c);
        return *this;
      }
      NumberText &
      operator<<(const char *s)
      {
        buffer.append(s);
        return *this;
      }
      void
      flush()
      {
        out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        buffer.clear();
      }

    private:
      template <typename T>
      NumberText &
      put(const T x)
      {
        char text[32];
        const auto end = std::to_chars(text, text + sizeof text, x).ptr;
        buffer.append(text, end);
        if (buffer.size() > (1u << 20))
          flush();
        return *this;
      }
      std::ostream &out;
      std::string buffer;
    };
  } // namespace

  void
  write_msh(std::ostream &out, const VolumeMesh &volume, const SurfaceMesh &surface, const MshOptions &options)
  {
    out.precision(17);
    const auto sides = triangle_sides(volume, surface);
    std::map<Group, std::vector<std::uint32_t>> groups;
    for (std::uint32_t k = 0; k < surface.triangles.size(); ++k)
      {
        const bool interface = sides[k][1] != 0;
        if (interface && !options.interface_elements)
          continue;
        groups[{surface.tags.empty() ? 0 : surface.tags[k], interface}].push_back(k);
      }
    std::map<int, std::vector<std::size_t>> regions;
    for (std::size_t i = 0; i < volume.tets.size(); ++i)
      regions[volume.regions[i]].push_back(i);

    // Physical surfaces are the input's positive tags, with the input's
    // names; a triangle of tag 0 or below lies in an entity of no
    // physical group (a reader gives it its default, deal.II boundary id 0).
    // Every physical group has a name: deal.II's file-name reader (through
    // the Gmsh API) takes an unnamed group's id as 0, a named one's as its
    // number (or as the MaterialID/BoundaryID the name spells out).
    std::map<int, std::string> names;
    for (const auto &[g, list] : groups)
      if (g.tag > 0)
        {
          const std::string *n = name_of(surface.tag_names, g.tag);
          names.emplace(g.tag, n != nullptr ? *n : "surface_" + std::to_string(g.tag));
        }
    out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
    out << "$PhysicalNames\n" << names.size() + regions.size() << "\n";
    for (const auto &[tag, name] : names)
      out << "2 " << tag << " " << msh_name(name) << "\n";
    for (const auto &[r, list] : regions)
      {
        const std::string *n = name_of(options.region_names, r);
        if (n == nullptr)
          n = name_of(surface.region_names, r);
        out << "3 " << r << " " << msh_name(n != nullptr ? *n : "region_" + std::to_string(r)) << "\n";
      }
    out << "$EndPhysicalNames\n";
    out << "$Entities\n0 0 " << groups.size() << " " << regions.size() << "\n";
    Point3 lo = volume.points.front(), hi = lo;
    for (const Point3 &p : volume.points)
      for (unsigned int d = 0; d < 3; ++d)
        lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
    auto box = [&]() { return std::to_string(lo[0]) + " " + std::to_string(lo[1]) + " " + std::to_string(lo[2]) +
                              " " + std::to_string(hi[0]) + " " + std::to_string(hi[1]) + " " + std::to_string(hi[2]); };
    int entity = 0;
    for (const auto &[g, list] : groups)
      out << ++entity << " " << box() << (g.tag > 0 ? " 1 " + std::to_string(g.tag) : std::string(" 0")) << " 0\n";
    for (const auto &[r, list] : regions)
      out << r << " " << box() << " 1 " << r << " 0\n";
    out << "$EndEntities\n$Nodes\n1 " << volume.points.size() << " 1 " << volume.points.size() << "\n";
    out << "3 " << (regions.empty() ? 1 : regions.begin()->first) << " 0 " << volume.points.size() << "\n";
    {
      NumberText text(out);
      for (std::uint64_t v = 0; v < volume.points.size(); ++v)
        text << v + 1 << '\n';
      for (const Point3 &p : volume.points)
        text << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    }
    std::size_t n_triangles = 0;
    for (const auto &[g, list] : groups)
      n_triangles += list.size();
    out << "$EndNodes\n$Elements\n"
        << groups.size() + regions.size() << " " << n_triangles + volume.tets.size() << " 1 "
        << n_triangles + volume.tets.size() << "\n";
    std::uint64_t element = 0;
    entity = 0;
    for (const auto &[g, list] : groups)
      {
        out << "2 " << ++entity << " 2 " << list.size() << "\n";
        NumberText text(out);
        for (const std::uint32_t k : list)
          {
            const auto &t = surface.triangles[k];
            text << ++element << ' ' << std::uint64_t(t[0] + 1) << ' ' << std::uint64_t(t[1] + 1) << ' '
                 << std::uint64_t(t[2] + 1) << '\n';
          }
      }
    for (const auto &[r, list] : regions)
      {
        out << "3 " << r << " 4 " << list.size() << "\n";
        NumberText text(out);
        for (const std::size_t i : list)
          {
            const auto &t = volume.tets[i];
            text << ++element << ' ' << std::uint64_t(t[0] + 1) << ' ' << std::uint64_t(t[1] + 1) << ' '
                 << std::uint64_t(t[2] + 1) << ' ' << std::uint64_t(t[3] + 1) << '\n';
          }
      }
    out << "$EndElements\n";
  }

  void
  write_medit(std::ostream &out, const VolumeMesh &volume, const SurfaceMesh &surface)
  {
    // The same numbers as text as write_msh() (NumberText): iostream
    // formatting was 5% of a whole run on boot.obj (perf).
    NumberText text(out);
    text << "MeshVersionFormatted 2\nDimension 3\nVertices\n" << std::uint64_t(volume.points.size()) << '\n';
    for (const Point3 &p : volume.points)
      text << p[0] << ' ' << p[1] << ' ' << p[2] << " 0\n";
    text << "Triangles\n" << std::uint64_t(surface.triangles.size()) << '\n';
    for (std::size_t k = 0; k < surface.triangles.size(); ++k)
      {
        const auto &t = surface.triangles[k];
        text << std::uint64_t(t[0] + 1) << ' ' << std::uint64_t(t[1] + 1) << ' ' << std::uint64_t(t[2] + 1) << ' '
             << std::int64_t(surface.tags.empty() ? 0 : surface.tags[k]) << '\n';
      }
    text << "Tetrahedra\n" << std::uint64_t(volume.tets.size()) << '\n';
    for (std::size_t i = 0; i < volume.tets.size(); ++i)
      {
        const auto &t = volume.tets[i];
        text << std::uint64_t(t[0] + 1) << ' ' << std::uint64_t(t[1] + 1) << ' ' << std::uint64_t(t[2] + 1) << ' '
             << std::uint64_t(t[3] + 1) << ' ' << std::int64_t(volume.regions[i]) << '\n';
      }
    text << "End\n";
  }

  void
  write_volume_mesh(const std::string &path, const VolumeMesh &volume, const SurfaceMesh &surface,
                    const MshOptions &options)
  {
    auto ends_with = [&](const std::string &e) {
      return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
    };
    if (ends_with(".msh"))
      write_atomically(path, [&](std::ostream &o) { write_msh(o, volume, surface, options); });
    else if (ends_with(".mesh"))
      write_atomically(path, [&](std::ostream &o) { write_medit(o, volume, surface); });
    else if (ends_with(".vtu"))
      write_atomically(path, [&](std::ostream &o) { write_vtu(o, volume); });
    else
      throw Error("unknown output format for '" + path + "': use .msh (Gmsh 4.1), .mesh (MEDIT) or .vtu (VTK)");
  }
} // namespace intact
