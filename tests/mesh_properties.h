// Independent checks of a recovered volume mesh against its input surface:
// the properties intact promises, asserted from the output arrays alone.
#pragma once

#include <intact/geometry/predicates.h>
#include <intact/geometry/quality.h>
#include <intact/recovery/boundary_constraints.h>
#include <intact/recovery/recover_boundary.h>

#include "test_support.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>

namespace intact::testing
{
  /// Every tet strictly positive (exact); every input triangle a face of one
  /// or two tets; every face of one tet only is an input triangle; no point
  /// beyond the input points lies on a boundary face; the volume is the
  /// enclosed volume.
  inline void
  check_recovered_mesh(const SurfaceMesh &surface, const VolumeMesh &mesh, const bool oriented_input = true)
  {
    const auto &p = mesh.points;
    BOOST_REQUIRE(p.size() >= surface.points.size());
    for (std::size_t i = 0; i < surface.points.size(); ++i)
      BOOST_REQUIRE(p[i] == surface.points[i]);
    std::map<FaceKey, int> faces;
    double volume = 0;
    for (const auto &t : mesh.tets)
      {
        BOOST_REQUIRE_EQUAL(orient3d(p[t[0]], p[t[1]], p[t[2]], p[t[3]]), 1);
        for (unsigned int f = 0; f < 4; ++f)
          ++faces[make_face_key(t[(f + 1) % 4], t[(f + 2) % 4], t[(f + 3) % 4])];
        volume += signed_volume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
      }
    std::map<FaceKey, int> input;
    double enclosed = 0;
    for (const auto &t : surface.triangles)
      {
        const FaceKey k = make_face_key(t[0], t[1], t[2]);
        ++input[k];
        BOOST_REQUIRE_MESSAGE(faces.count(k), "input triangle " << t[0] << " " << t[1] << " " << t[2] << " is not a face");
        enclosed += signed_volume({0, 0, 0}, p[t[0]], p[t[1]], p[t[2]]);
      }
    for (const auto &[k, n] : faces)
      {
        BOOST_REQUIRE(n <= 2);
        if (n == 1)
          BOOST_REQUIRE_MESSAGE(input.count(k), "boundary face " << k[0] << " " << k[1] << " " << k[2]
                                                                 << " is not an input triangle");
        if (input.count(k))
          for (const VertexId v : k)
            BOOST_REQUIRE(v < surface.points.size());
      }
    // Consistently oriented single shells (or disjoint ones): the tets fill
    // exactly the enclosed volume.
    if (oriented_input)
      BOOST_CHECK_CLOSE(volume, std::abs(enclosed), 1e-6);
  }

  /// The volume of the tets (floating-point sum).
  inline double
  mesh_volume(const VolumeMesh &mesh)
  {
    double v = 0;
    for (const auto &t : mesh.tets)
      v += signed_volume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    return v;
  }
} // namespace intact::testing
