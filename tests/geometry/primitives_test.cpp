// Simple solids as closed meshes: each a closed outward solid, with the exact volume where it is exact (the
// box) and containing the true solid where it circumscribes it (cylinder, sphere); a capsule as long and as
// wide as asked.
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/geometry/primitives.h>

#include "support/invariants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace graspkit::testing {
namespace {

using geometry::Vec3;

TEST(Primitives, ClosedSolidsContainingTheTrueOnes) {
  const geometry::TriangleMesh box = geometry::box_mesh(Vec3(1, 2, 3));
  EXPECT_TRUE(is_closed_solid(box));
  EXPECT_DOUBLE_EQ(geometry::mass_properties(box).volume, 6.0);
  EXPECT_LT(geometry::mass_properties(box).center_of_mass.norm(), 1e-15);

  const geometry::TriangleMesh cylinder = geometry::cylinder_mesh(0.5, 2, 24);
  EXPECT_TRUE(is_closed_solid(cylinder));
  const double v = geometry::mass_properties(cylinder).volume, exact = M_PI * 0.25 * 2;
  EXPECT_GT(v, exact);
  EXPECT_LT(v, exact * 1.02);
  const geometry::BoundingBox b = geometry::bounding_box(cylinder);
  EXPECT_DOUBLE_EQ(b.min.z(), -1);
  EXPECT_DOUBLE_EQ(b.max.z(), 1);

  const geometry::TriangleMesh sphere = geometry::sphere_mesh(1, 8, 16);
  EXPECT_TRUE(is_closed_solid(sphere));
  // Every face's plane at least the radius from the centre: the mesh holds the ball.
  for (const geometry::Triangle& t : sphere.triangles) {
    const Vec3 &p = sphere.vertices[t[0]], &q = sphere.vertices[t[1]], &r = sphere.vertices[t[2]];
    const Vec3 n = (q - p).cross(r - p).normalized();
    EXPECT_GE(n.dot(p), 1 - 1e-12);
  }
}

TEST(Primitives, CapsuleAlongItsSegment) {
  const Vec3 a(0, 0, 0), b(0, 0.3, 0.4);
  const geometry::TriangleMesh capsule = geometry::capsule_mesh(a, b, 0.1);
  EXPECT_TRUE(is_closed_solid(capsule));
  double farthest = 0;
  for (const Vec3& p : capsule.vertices) {
    // Every vertex is on the capsule's surface: radius 0.1 from the segment.
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    EXPECT_NEAR((p - (a + t * (b - a))).norm(), 0.1, 1e-12);
    farthest = std::max(farthest, (p - a).norm());
  }
  EXPECT_NEAR(farthest, 0.6, 1e-12);  // the tip beyond b: the segment's 0.5 and the radius
  const double exact = M_PI * 0.01 * 0.5 + 4.0 / 3.0 * M_PI * 0.001;
  EXPECT_NEAR(geometry::mass_properties(capsule).volume, exact, 0.05 * exact);
}

}  // namespace
}  // namespace graspkit::testing
