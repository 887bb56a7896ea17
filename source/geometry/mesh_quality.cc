#include <intact/geometry/mesh_quality.h>
#include <intact/geometry/quality.h>

#include <algorithm>
#include <sstream>

namespace intact
{
  QualityStatistics
  measure_quality(const std::vector<Point3> &points, const std::vector<std::array<VertexId, 4>> &tets)
  {
    QualityStatistics s;
    s.dihedral_histogram.assign(180, 0);
    s.tets = tets.size();
    if (tets.empty())
      return s;
    s.gamma_min = s.edge_ratio_min = s.radius_ratio_min = 1e300;
    s.dihedral_min = 180;
    for (const auto &t : tets)
      {
        const Point3 &a = points[t[0]], &b = points[t[1]], &c = points[t[2]], &d = points[t[3]];
        const double g = gamma_quality(a, b, c, d), e = edge_ratio(a, b, c, d), r = radius_ratio(a, b, c, d);
        s.gamma_min = std::min(s.gamma_min, g);
        s.edge_ratio_min = std::min(s.edge_ratio_min, e);
        s.radius_ratio_min = std::min(s.radius_ratio_min, r);
        s.gamma_avg += g;
        s.edge_ratio_avg += e;
        s.radius_ratio_avg += r;
        const auto angles = dihedral_angles(a, b, c, d);
        double smallest = 180;
        for (const double angle : angles)
          {
            smallest = std::min(smallest, angle);
            s.dihedral_max = std::max(s.dihedral_max, angle);
            for (unsigned int k = 0; k < s.sharp_angle_histogram.size(); ++k)
              s.sharp_angle_histogram[k] += angle < 0.3 * (k + 1) ? 1 : 0;
            ++s.dihedral_histogram[std::min<std::size_t>(179, static_cast<std::size_t>(angle))];
          }
        s.dihedral_min = std::min(s.dihedral_min, smallest);
        s.dihedral_min_avg += smallest;
      }
    const double n = static_cast<double>(tets.size());
    s.gamma_avg /= n;
    s.edge_ratio_avg /= n;
    s.radius_ratio_avg /= n;
    s.dihedral_min_avg /= n;
    return s;
  }

  std::string
  QualityStatistics::json_fields(const std::string &indent) const
  {
    std::ostringstream o;
    o.precision(6);
    const std::pair<const char *, double> values[] = {
      {"gamma_min", gamma_min},           {"gamma_avg", gamma_avg},
      {"edge_ratio_min", edge_ratio_min}, {"edge_ratio_avg", edge_ratio_avg},
      {"radius_ratio_min", radius_ratio_min}, {"radius_ratio_avg", radius_ratio_avg},
      {"dihedral_min", dihedral_min},     {"dihedral_min_avg", dihedral_min_avg},
      {"dihedral_max", dihedral_max}};
    for (const auto &[key, value] : values)
      o << indent << '"' << key << "\": " << value << ",\n";
    const auto list = [&o](const auto &counts) {
      o << '[';
      for (std::size_t k = 0; k < counts.size(); ++k)
        o << (k ? ", " : "") << counts[k];
      o << ']';
    };
    o << indent << "\"sharp_angle_histogram\": ";
    list(sharp_angle_histogram);
    o << ",\n" << indent << "\"dihedral_histogram\": ";
    list(dihedral_histogram);
    return o.str();
  }
} // namespace intact
