// Shared invariant checks: what every closed solid a module returns must satisfy.
#pragma once

#include <graspkit/geometry/mass_properties.h>
#include <graspkit/geometry/mesh_validity.h>

#include <gtest/gtest.h>

#include <cstring>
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

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Triangle by triangle, the corners are at the same positions, bit for bit.
inline void expect_same_corners(const geometry::TriangleMesh& a, const geometry::TriangleMesh& b) {
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t f = 0; f < a.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) {
        const double x = a.vertices[a.triangles[f][k]][d], y = b.vertices[b.triangles[f][k]][d];
        ASSERT_TRUE(same_bits(x, y)) << "triangle " << f << " corner " << k << ": " << x << " vs " << y;
      }
}

}  // namespace graspkit::testing
