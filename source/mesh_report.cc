#include "mesh_report.h"

#include <cstdio>
#include <sstream>

namespace intact
{
  namespace internal
  {
    namespace
    {
      const char *
      when(const int w)
      {
        return w == 0 ? "\"never\"" : w == 1 ? "\"when-needed\"" : "\"always\"";
      }

      const char *
      on_off(const bool b)
      {
        return b ? "true" : "false";
      }
    } // namespace

    std::string
    options_json(const MeshOptions &o)
    {
      const RecoveryOptions &r = o.recovery;
      const RefinementOptions &f = o.refinement.refinement;
      const OptimizationOptions &q = o.refinement.optimization;
      std::ostringstream s;
      s.precision(17);
      s << "{\"steiner_order\": " << (r.steiner_order == SteinerOrder::paper ? "\"paper\"" : "\"random\"")
        << ", \"seed\": " << r.random_seed << ", \"retries\": " << r.suppression_retries
        << ", \"planar_patches\": " << when(int(r.planar_patches)) << ", \"deep_flips\": " << when(int(r.deep_flips))
        << ", \"plane_flips\": " << on_off(r.plane_flips) << ", \"volume_points\": " << on_off(r.volume_points)
        << ", \"segment_point_removal\": " << on_off(r.segment_point_removal)
        << ", \"flip_eligibility\": " << on_off(r.flip_eligibility) << ", \"holes\": " << r.holes.size()
        << ", \"regions\": " << r.regions.size() << ", \"refine\": " << on_off(o.refine);
      if (o.refine)
        s << ", \"quality\": " << f.radius_edge_bound << ", \"min_dihedral\": " << f.sliver_bound
          << ", \"size\": " << f.size << ", \"max_points\": " << o.max_points
          << ", \"extra_rounds\": " << q.extra_rounds << ", \"raise_worst\": " << on_off(q.raise_step > 0);
      s << ", \"threads\": " << o.threads << "}";
      return s.str();
    }
  } // namespace internal

  std::string
  MeshReport::to_json(const MeshStatus status) const
  {
    std::ostringstream o;
    o.precision(17);
    std::string recovered = recovery.to_json();
    const std::size_t open = recovered.find('{'), close = recovered.find_last_of('}');
    recovered = recovered.substr(open + 1, close - open - 1);
    recovered.erase(recovered.find_last_not_of(" \n") + 1);
    const OptimizationReport &p = refinement.optimization;
    o << "{\n  \"intact_version\": \"" << version() << "\",\n  \"status\": \"" << to_string(status)
      << "\",\n  \"options\": " << options_json << "," << recovered << ",\n"
      << "  \"refined\": " << (refined ? "true" : "false") << ",\n"
      << "  \"refinement_points\": " << refinement.refinement.inserted << ",\n"
      << "  \"refinement_rejected_boundary\": " << refinement.refinement.rejected_boundary << ",\n"
      << "  \"refinement_rejected_spacing\": " << refinement.refinement.rejected_spacing << ",\n"
      << "  \"refinement_point_limit_reached\": " << (refinement.refinement.point_limit_reached ? "true" : "false")
      << ",\n"
      << "  \"tets_below_dihedral_target\": " << tets_below_dihedral_target << ",\n"
      << "  \"optimization_edge_removals\": " << p.edge_removals << ",\n"
      << "  \"optimization_flips_23\": " << p.flips_23 << ",\n"
      << "  \"optimization_smoothed\": " << p.smoothed << ",\n"
      << "  \"optimization_insertions\": " << p.inserted << ",\n"
      << "  \"optimization_collapsed\": " << p.collapsed << ",\n"
      << "  \"optimization_cavity_relocations\": " << p.relocated_in_cavity << ",\n"
      << "  \"optimization_rounds\": " << p.rounds << ",\n"
      << "  \"optimization_raised_stages\": " << p.raised_stages << ",\n"
      << "  \"optimization_worst_tet_passes\": " << p.worst_tet_passes << ",\n"
      << "  \"optimization_worst_tet_moves\": " << p.worst_climbed << ",\n"
      << "  \"optimization_worst_tet_neighbour_moves\": " << p.worst_climbed_after_neighbour << ",\n"
      << "  \"optimization_worst_tet_flips\": " << p.worst_flipped << ",\n"
      << "  \"optimization_worst_tet_insertions\": " << p.worst_inserted << ",\n"
      << "  \"optimization_worst_tet_relocations\": " << p.worst_relocated << ",\n"
      << "  \"optimization_polish_flips\": " << p.polish_flips;
    if (quality_measured)
      o << ",\n" << quality.json_fields();
    o << "\n}\n";
    return o.str();
  }
} // namespace intact
