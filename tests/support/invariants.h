// Shared invariant checks: what every closed solid a module returns must satisfy.
#pragma once

#include <graspkit/geometry/mass_properties.h>
#include <graspkit/geometry/mesh_validity.h>

#include <gtest/gtest.h>

#include <string>

namespace graspkit::testing {

/// Closed, manifold, consistently oriented, no zero-area triangles, positive volume.
inline ::testing::AssertionResult is_closed_solid(const geometry::TriangleMesh& mesh) {
  geometry::ValidityOptions fast;
  fast.check_self_intersections = false;
  const geometry::ValidityReport r = geometry::check_validity(mesh, fast);
  if (!r.closed) return ::testing::AssertionFailure() << r.boundary_edges << " boundary edges";
  if (!r.manifold())
    return ::testing::AssertionFailure() << r.non_manifold_edges << " non-manifold edges, "
                                         << r.non_manifold_vertices << " non-manifold vertices";
  if (!r.oriented) return ::testing::AssertionFailure() << r.misoriented_edges << " misoriented edges";
  if (r.degenerate_faces) return ::testing::AssertionFailure() << r.degenerate_faces << " degenerate faces";
  const double volume = geometry::mass_properties(mesh).volume;
  if (!(volume > 0)) return ::testing::AssertionFailure() << "volume " << volume;
  return ::testing::AssertionSuccess();
}

}  // namespace graspkit::testing
