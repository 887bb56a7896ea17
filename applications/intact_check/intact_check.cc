// intact-check SURFACE VOLUME [--json FILE]: an independent check of a
// tetrahedral mesh against the surface it was made from.  It uses nothing
// of intact's mesher, only the file readers and the exact predicates:
//
//   1. every tet is strictly positive (exact orient3d);
//   2. no face is shared by more than two tets;
//   3. every input triangle is a face, found by its exact coordinates;
//   4. every face of a single tet (a boundary face) is an input triangle;
//   5. no vertex other than an input vertex lies on the surface (exact:
//      coplanar with a triangle and inside it);
//   6. the tets' volume equals the volume bounded by the input triangles
//      that bound the mesh, each taken with the orientation of the tet it
//      bounds: so interfaces between regions and the walls of holes count
//      as they should whatever the input orientation (floating-point sums,
//      relative difference below 1e-9).
//
// Exit codes: 0 all hold, 1 some do not, 2 a file cannot be read.

#include <intact/geometry/predicates.h>
#include <intact/geometry/projection.h>
#include <intact/geometry/mesh_quality.h>
#include <intact/geometry/quality.h>
#include <intact/io/read_surface.h>
#include <intact/io/write_atomically.h>
#include <intact/geometry/bounding_box.h>
#include <intact/io/write_quality_plot.h>

#include "common/output_paths.h"
#include <intact/recovery/boundary_constraints.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

namespace
{
  using namespace intact;

  struct Volume
  {
    std::vector<Point3> points;
    std::vector<std::array<VertexId, 4>> tets;
  };

  bool
  ends_with(const std::string &s, const std::string &e)
  {
    return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
  }

  /// Gmsh MSH 4.1 ASCII: nodes of every block, elements of type 4.
  Volume
  read_msh(std::istream &in)
  {
    Volume v;
    std::map<std::size_t, VertexId> id;
    std::string line;
    while (std::getline(in, line))
      if (line == "$Nodes")
        {
          std::size_t blocks, n, lo, hi;
          in >> blocks >> n >> lo >> hi;
          for (std::size_t b = 0; b < blocks; ++b)
            {
              int dim, tag, parametric;
              std::size_t count;
              in >> dim >> tag >> parametric >> count;
              std::vector<std::size_t> tags(count);
              for (auto &t : tags)
                in >> t;
              for (const std::size_t t : tags)
                {
                  Point3 p;
                  in >> p[0] >> p[1] >> p[2];
                  id[t] = static_cast<VertexId>(v.points.size());
                  v.points.push_back(p);
                }
            }
        }
      else if (line == "$Elements")
        {
          std::size_t blocks, n, lo, hi;
          in >> blocks >> n >> lo >> hi;
          for (std::size_t b = 0; b < blocks; ++b)
            {
              int dim, tag, type;
              std::size_t count;
              in >> dim >> tag >> type >> count;
              const int nodes = type == 4 ? 4 : type == 2 ? 3 : type == 1 ? 2 : type == 15 ? 1 : -1;
              if (nodes < 0)
                throw std::runtime_error("element type " + std::to_string(type) + " is not read");
              for (std::size_t e = 0; e < count; ++e)
                {
                  std::size_t element, node[4];
                  in >> element;
                  for (int k = 0; k < nodes; ++k)
                    in >> node[k];
                  if (type == 4)
                    v.tets.push_back({id.at(node[0]), id.at(node[1]), id.at(node[2]), id.at(node[3])});
                }
            }
        }
    if (!in.eof() && in.fail())
      throw std::runtime_error("malformed MSH file");
    return v;
  }

  /// MEDIT .mesh: Vertices and Tetrahedra sections.
  Volume
  read_medit(std::istream &in)
  {
    Volume v;
    for (std::string word; in >> word;)
      if (word[0] == '#')
        std::getline(in, word); // a comment, which may name a section ("# Set of Tetrahedra")
      else if (word == "Vertices")
        {
          std::size_t n;
          in >> n;
          v.points.resize(n);
          for (auto &p : v.points)
            {
              int ref;
              in >> p[0] >> p[1] >> p[2] >> ref;
            }
        }
      else if (word == "Tetrahedra")
        {
          std::size_t n;
          in >> n;
          for (std::size_t i = 0; i < n; ++i)
            {
              std::size_t a, b, c, d;
              int ref;
              in >> a >> b >> c >> d >> ref;
              v.tets.push_back({VertexId(a - 1), VertexId(b - 1), VertexId(c - 1), VertexId(d - 1)});
            }
        }
    if (in.fail() && !in.eof())
      throw std::runtime_error("malformed MEDIT file");
    for (const auto &t : v.tets)
      for (const VertexId x : t)
        if (x >= v.points.size())
          throw std::runtime_error("a tetrahedron names vertex " + std::to_string(x + 1) + " of " +
                                   std::to_string(v.points.size()));
    return v;
  }

  /// Exact: does p lie on the closed triangle abc?
  bool
  on_triangle(const Point3 &p, const Point3 &a, const Point3 &b, const Point3 &c)
  {
    if (orient3d(a, b, c, p) != 0)
      return false;
    // Project along an axis the triangle is not parallel to (exact copies).
    const unsigned int drop = non_degenerate_drop(a, b, c);
    if (drop == 3)
      return false;
    auto q = [&](const Point3 &x) { return drop_coordinate(x, drop); };
    const int s = orient2d(q(a), q(b), q(c));
    return s * orient2d(q(a), q(b), q(p)) >= 0 && s * orient2d(q(b), q(c), q(p)) >= 0 &&
           s * orient2d(q(c), q(a), q(p)) >= 0;
  }

  struct Report
  {
    std::size_t non_positive = 0, overused_faces = 0, missing_triangles = 0, extra_boundary_faces = 0,
                boundary_steiner_points = 0;
    /// In units of cube_of_unit (the cube of a power of two near the model's size).
    double volume = 0, enclosed = 0, cube_of_unit = 1;
    std::vector<std::string> problems;
    void
    problem(const std::string &p)
    {
      if (problems.size() < 20)
        problems.push_back(p);
    }
  };
} // namespace

namespace
{
  /// Triangles by the cells of a uniform grid their bounding boxes touch.
  class TriangleGrid
  {
  public:
    TriangleGrid(const SurfaceMesh &s)
      : s(s)
    {
      lo = hi = s.points.front();
      for (const Point3 &p : s.points)
        for (int d = 0; d < 3; ++d)
          lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
      const double n = std::cbrt(double(s.triangles.size()));
      for (int d = 0; d < 3; ++d)
        size[d] = std::max(1, std::min(256, int(n))), h[d] = (hi[d] - lo[d]) / size[d] + 1e-300;
      cells.resize(std::size_t(size[0]) * size[1] * size[2]);
      for (std::uint32_t k = 0; k < s.triangles.size(); ++k)
        {
          std::array<int, 3> a{}, b{};
          for (int d = 0; d < 3; ++d)
            {
              double l = hi[d], u = lo[d];
              for (const VertexId v : s.triangles[k])
                l = std::min(l, s.points[v][d]), u = std::max(u, s.points[v][d]);
              a[d] = cell(l, d), b[d] = cell(u, d);
            }
          for (int i = a[0]; i <= b[0]; ++i)
            for (int j = a[1]; j <= b[1]; ++j)
              for (int m = a[2]; m <= b[2]; ++m)
                cells[(std::size_t(i) * size[1] + j) * size[2] + m].push_back(k);
        }
    }

    /// The triangle p lies on (exact), or -1.
    long
    triangle_under(const Point3 &p) const
    {
      for (int d = 0; d < 3; ++d)
        if (p[d] < lo[d] || p[d] > hi[d])
          return -1;
      // Cell borders are floating point: look in the neighbouring cells too.
      const int i0 = cell(p[0], 0), j0 = cell(p[1], 1), m0 = cell(p[2], 2);
      for (int i = std::max(0, i0 - 1); i <= std::min(size[0] - 1, i0 + 1); ++i)
        for (int j = std::max(0, j0 - 1); j <= std::min(size[1] - 1, j0 + 1); ++j)
          for (int m = std::max(0, m0 - 1); m <= std::min(size[2] - 1, m0 + 1); ++m)
            for (const std::uint32_t k : cells[(std::size_t(i) * size[1] + j) * size[2] + m])
              {
                const auto &t = s.triangles[k];
                if (on_triangle(p, s.points[t[0]], s.points[t[1]], s.points[t[2]]))
                  return long(k);
              }
      return -1;
    }

  private:
    int
    cell(const double x, const int d) const
    {
      return std::max(0, std::min(size[d] - 1, int((x - lo[d]) / h[d])));
    }
    const SurfaceMesh &s;
    Point3 lo, hi;
    std::array<int, 3> size;
    std::array<double, 3> h;
    std::vector<std::vector<std::uint32_t>> cells;
  };

  /// @p x for JSON: a number, or null where it overflowed a double.
  std::string
  json_number(const double x)
  {
    if (!std::isfinite(x))
      return "null";
    std::ostringstream o;
    o.precision(17);
    o << x;
    return o.str();
  }

  Report
  check(const SurfaceMesh &surface, const Volume &volume)
  {
    Report r;
    const auto &p = volume.points;
    // The volumes are summed in coordinates about the box's centre, scaled
    // by a power of two near its size: about the origin, a unit cube at
    // 1e15 summed to 0, and one of size 1e150 to inf and nan.
    const auto [lo, hi] = bounding_box(p);
    const Point3 centre{lo[0] / 2 + hi[0] / 2, lo[1] / 2 + hi[1] / 2, lo[2] / 2 + hi[2] / 2};
    const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300});
    int exponent = 0;
    std::frexp(extent, &exponent);
    const double unit = std::ldexp(1.0, exponent);
    r.cube_of_unit = unit * unit * unit;
    const auto local = [&](const Point3 &x) -> Point3 {
      return {(x[0] - centre[0]) / unit, (x[1] - centre[1]) / unit, (x[2] - centre[2]) / unit};
    };
    std::map<Point3, VertexId> by_point;
    for (VertexId v = 0; v < p.size(); ++v)
      by_point.emplace(p[v], v);
    std::vector<VertexId> of_input(surface.points.size(), invalid_vertex);
    std::vector<char> is_input(p.size(), 0);
    for (std::size_t k = 0; k < surface.points.size(); ++k)
      if (const auto it = by_point.find(surface.points[k]); it != by_point.end())
        of_input[k] = it->second, is_input[it->second] = 1;
    std::map<FaceKey, int> faces;
    std::map<FaceKey, std::array<VertexId, 3>> outward; // as the tet sees it, normal out
    for (std::size_t i = 0; i < volume.tets.size(); ++i)
      {
        const auto &t = volume.tets[i];
        r.volume += signed_volume(local(p[t[0]]), local(p[t[1]]), local(p[t[2]]), local(p[t[3]]));
        if (orient3d(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) <= 0 && ++r.non_positive)
          r.problem("tet " + std::to_string(i) + " is not strictly positive");
        for (unsigned int f = 0; f < 4; ++f)
          {
            const auto &fv = tet_numbering::face_vertex[f];
            const FaceKey key = make_face_key(t[fv[0]], t[fv[1]], t[fv[2]]);
            ++faces[key];
            outward[key] = {t[fv[0]], t[fv[2]], t[fv[1]]}; // the tet lies on the positive side: reversed
          }
      }
    std::map<FaceKey, bool> input;
    for (std::size_t k = 0; k < surface.triangles.size(); ++k)
      {
        const auto &t = surface.triangles[k];
        const Point3 &a = surface.points[t[0]], &b = surface.points[t[1]], &c = surface.points[t[2]];
        const VertexId x = of_input[t[0]], y = of_input[t[1]], z = of_input[t[2]];
        const FaceKey key = make_face_key(x, y, z);
        if (const auto it = faces.find(key); it != faces.end() && it->second == 1)
          {
            const auto &o = outward.at(key);
            r.enclosed += signed_volume({0, 0, 0}, local(p[o[0]]), local(p[o[1]]), local(p[o[2]]));
          }
        input[key] = true;
        if (x == invalid_vertex || y == invalid_vertex || z == invalid_vertex || !faces.count(key))
          {
            ++r.missing_triangles;
            r.problem("input triangle " + std::to_string(k) + " (" + to_string(a) + ", " + to_string(b) + ", " +
                      to_string(c) + ") is not a face");
          }
      }
    for (const auto &[key, count] : faces)
      {
        if (count > 2 && ++r.overused_faces)
          r.problem("a face is shared by " + std::to_string(count) + " tets");
        if (count == 1 && !input.count(key) && ++r.extra_boundary_faces)
          r.problem("boundary face at " + to_string(p[key[0]]) + " is not an input triangle");
      }
    const TriangleGrid grid(surface);
    for (VertexId v = 0; v < p.size(); ++v)
      if (!is_input[v])
        if (const long k = grid.triangle_under(p[v]); k >= 0 && ++r.boundary_steiner_points)
          r.problem("point " + std::to_string(v) + " at " + to_string(p[v]) + " lies on input triangle " +
                    std::to_string(k));
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  std::string surface_path, volume_path, json, plot, against;
  for (int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      if (a == "-h" || a == "--help")
        {
          std::cout << "usage: intact-check SURFACE(.off|.obj|.stl|.smesh) VOLUME(.msh|.mesh) [--json FILE]\n"
                       "                    [--plot FILE.svg|FILE.png [--against VOLUME2]]\n"
                       "Checks, with exact predicates, that every tet is positive, every input triangle a face,\n"
                       "every boundary face an input triangle, no other point on the surface, and the volume;\n"
                       "reports the element quality (gamma, edge and radius ratios, dihedral angles).\n"
                       "--plot draws VOLUME's dihedral-angle distribution, over VOLUME2's if given.\n"
                       "Exit codes: 0 valid, 1 not valid, 2 a file cannot be read.\n";
          return 0;
        }
      if (a == "--json" && i + 1 < argc)
        json = argv[++i];
      else if (a == "--plot" && i + 1 < argc)
        plot = argv[++i];
      else if (a == "--against" && i + 1 < argc)
        against = argv[++i];
      else if (surface_path.empty())
        surface_path = a;
      else if (volume_path.empty())
        volume_path = a;
      else
        {
          std::cerr << "intact-check: unexpected argument " << a << "\n";
          return 2;
        }
    }
  if (volume_path.empty())
    {
      std::cerr << "intact-check: usage: intact-check SURFACE VOLUME [--json FILE]\n";
      return 2;
    }
  // Neither report may overwrite an input or the other report.
  for (const std::string &input : {surface_path, volume_path, against})
    if (const std::string problem = input.empty() ? "" : tools::check_output_paths(input, {{"--json", json}, {"--plot", plot}});
        !problem.empty())
      {
        std::cerr << "intact-check: " << problem << "\n";
        return 2;
      }
  tools::clean_up_on_signals();
  SurfaceMesh surface;
  Volume volume, other;
  const auto read_volume = [](const std::string &path) {
    std::string lower = path;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (!ends_with(lower, ".msh") && !ends_with(lower, ".mesh"))
      throw std::runtime_error("'" + path + "': unsupported volume mesh format " +
                               (lower.rfind('.') == std::string::npos ? std::string("(no extension)")
                                                                      : "'" + lower.substr(lower.rfind('.')) + "'") +
                               "; intact-check reads .msh (Gmsh 4.1) and .mesh (MEDIT)");
    std::ifstream in(path);
    if (!in)
      throw std::runtime_error("cannot open '" + path + "'");
    Volume v = ends_with(lower, ".msh") ? read_msh(in) : read_medit(in);
    if (v.tets.empty())
      throw std::runtime_error("'" + path + "' has no tetrahedra");
    return v;
  };
  try
    {
      surface = read_surface(surface_path);
      volume = read_volume(volume_path);
      if (!against.empty())
        other = read_volume(against);
    }
  catch (const std::exception &e)
    {
      std::cerr << "intact-check: " << e.what() << "\n";
      return 2;
    }
  const Report r = check(surface, volume);
  const QualityStatistics quality = measure_quality(volume.points, volume.tets);
  const double difference = std::abs(r.volume - std::abs(r.enclosed)) / std::max(1e-300, std::abs(r.enclosed));
  const bool valid = r.non_positive == 0 && r.overused_faces == 0 && r.missing_triangles == 0 &&
                     r.extra_boundary_faces == 0 && r.boundary_steiner_points == 0 && difference < 1e-9;
  std::ostringstream o;
  o.precision(17);
  o << "{\"valid\": " << (valid ? "true" : "false") << ", \"tets\": " << volume.tets.size()
    << ", \"points\": " << volume.points.size() << ", \"non_positive_tets\": " << r.non_positive
    << ", \"overused_faces\": " << r.overused_faces << ", \"missing_triangles\": " << r.missing_triangles
    << ", \"extra_boundary_faces\": " << r.extra_boundary_faces
    << ", \"boundary_steiner_points\": " << r.boundary_steiner_points << ", \"volume\": " << json_number(r.volume * r.cube_of_unit)
    << ", \"enclosed_volume\": " << json_number(std::abs(r.enclosed) * r.cube_of_unit)
    << ", \"relative_volume_difference\": " << difference;
  const std::string full = o.str() + ",\n \"quality\": {\n" + quality.json_fields("   ") + "}}\n";
  o << "}\n";
  if (!json.empty())
    try
      {
        write_atomically(json, [&](std::ostream &out) { out << full; });
      }
    catch (const std::exception &e)
      {
        std::cerr << "intact-check: " << e.what() << "\n";
        return 2;
      }
  if (!plot.empty())
    try
      {
        if (against.empty())
          write_quality_plot(plot, quality, volume_path);
        else
          write_quality_plot(plot, quality, volume_path, measure_quality(other.points, other.tets), against,
                             surface_path);
      }
    catch (const std::exception &e)
      {
        std::cerr << "intact-check: " << e.what() << "\n";
        return 2;
      }
  for (const auto &p : r.problems)
    std::cerr << "  " << p << "\n";
  if (difference >= 1e-9)
    std::cerr << "  the tets' volume " << r.volume * r.cube_of_unit << " differs from the enclosed volume "
              << std::abs(r.enclosed) * r.cube_of_unit
              << "\n";
  std::cout << (valid ? "valid: " : "NOT VALID: ") << o.str() << "quality: dihedral min " << quality.dihedral_min
            << " deg, max " << quality.dihedral_max << " deg, gamma min " << quality.gamma_min << " avg "
            << quality.gamma_avg << "\n";
  return valid ? 0 : 1;
}
