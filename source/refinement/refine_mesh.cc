#include <intact/refinement/refine_mesh.h>

#include <chrono>

namespace intact
{
  MeshRefinementReport
  refine_mesh(const SurfaceMesh &surface, VolumeMesh &volume, const MeshRefinementOptions &options)
  {
    using Clock = std::chrono::steady_clock;
    MeshRefinementReport report;
    DomainMesh domain = make_domain_mesh(surface, volume);
    const auto start = Clock::now();
    report.refinement = refine_interior(domain, options.refinement);
    const auto refined = Clock::now();
    OptimizationOptions optimization = options.optimization;
    if (options.refinement.size > 0)
      optimization.collapse_refinement_points = false;
    report.optimization = optimize_mesh(domain, optimization);
    report.seconds_refinement = std::chrono::duration<double>(refined - start).count();
    report.seconds_optimization = std::chrono::duration<double>(Clock::now() - refined).count();
    volume = extract_volume_mesh(domain);
    return report;
  }
} // namespace intact
