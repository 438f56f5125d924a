// Nearest points, ball tests and rays of SurfaceQueries against exact answers on boxes and spheres.
#include <graspkit/common/error.h>
#include <graspkit/geometry/surface_queries.h>

#include "support/mesh_generators.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace graspkit::testing {
namespace {

// Distance from p to the surface of the box [0,a]x[0,b]x[0,c], inside or out.
double box_distance(const Vec3& p, const Vec3& size) {
  const Vec3 outside = (-p).cwiseMax(p - size).cwiseMax(0.0);
  if (outside.squaredNorm() > 0) return outside.norm();
  return std::min({p.x(), p.y(), p.z(), size.x() - p.x(), size.y() - p.y(), size.z() - p.z()});
}

TEST(SurfaceQueries, NearestPointsOfABoxAreExact) {
  const Vec3 size(0.3, 0.5, 0.7);
  const geometry::SurfaceQueries box(testing::box(size.x(), size.y(), size.z()));
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(-0.5, 1.2);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p(u(random), u(random), u(random));
    const geometry::ClosestPoint c = box.closest(p);
    ASSERT_NEAR(c.distance, box_distance(p, size), 1e-15) << p.transpose();
    ASSERT_NEAR((c.point - p).norm(), c.distance, 1e-15);
    // A hint (any triangle) changes nothing but the speed.
    ASSERT_EQ(box.closest(p, i % 12).distance, c.distance);
    // The ball test agrees with the distance on both sides of it.
    ASSERT_TRUE(box.intersects_ball(p, c.distance * (1 + 1e-9) + 1e-12));
    ASSERT_FALSE(box.intersects_ball(p, c.distance * (1 - 1e-9)));
  }
}

TEST(SurfaceQueries, RaysHitWhereTheyMust) {
  const geometry::SurfaceQueries box(testing::box(1, 1, 1));
  // From inside to the exit face, with an unbounded and a bounded length alike.
  for (double max_t : {std::numeric_limits<double>::infinity(), 10.0}) {
    const auto hit = box.first_hit(Vec3(0.25, 0.5, 0.5), Vec3(1, 0, 0), max_t);
    ASSERT_TRUE(hit);
    EXPECT_DOUBLE_EQ(hit->t, 0.75);
    EXPECT_DOUBLE_EQ(hit->point.x(), 1.0);
    EXPECT_NEAR((hit->normal - Vec3(1, 0, 0)).norm(), 0, 1e-15);
  }
  EXPECT_FALSE(box.first_hit(Vec3(0.25, 0.5, 0.5), Vec3(1, 0, 0), 0.7));  // too short
  EXPECT_FALSE(box.first_hit(Vec3(2, 0.5, 0.5), Vec3(1, 0, 0), 10));      // pointing away
  // Through the diagonal edge that two triangles of a face share: no ray slips between them.
  for (int i = 1; i < 100; ++i) {
    const double s = i / 100.0;
    ASSERT_TRUE(box.first_hit(Vec3(s, s, 2), Vec3(0, 0, -1), 10)) << s;
    ASSERT_TRUE(box.first_hit(Vec3(s, 1 - s, 2), Vec3(0, 0, -1), 10)) << s;
  }
}

// A ball cast at a unit cube touches a face, an edge and a corner where the distances say; one that passes by
// or starts touching says so; and on a sphere mesh the cast agrees with stepping along the ray.
TEST(SurfaceQueries, SphereCastsTouchFacesEdgesAndCorners) {
  const geometry::SurfaceQueries cube(testing::box(1, 1, 1));
  const Vec3 down(0, 0, -1);
  EXPECT_NEAR(*cube.sphere_cast(Vec3(0.5, 0.5, 2), 0.1, down, 5), 0.9, 1e-12);  // face
  EXPECT_NEAR(*cube.sphere_cast(Vec3(1.05, 0.5, 2), 0.1, down, 5), 1 - std::sqrt(0.01 - 0.0025),
              1e-12);  // edge
  EXPECT_NEAR(*cube.sphere_cast(Vec3(1.05, 1.05, 2), 0.1, down, 5), 1 - std::sqrt(0.01 - 0.005),
              1e-12);  // corner
  EXPECT_NEAR(*cube.sphere_cast(Vec3(0.5, 0.5, 2), 0.1, Vec3(0, 0, -2), 5), 0.9, 1e-12)
      << "any length of direction";
  EXPECT_FALSE(cube.sphere_cast(Vec3(1.2, 0.5, 2), 0.1, down, 5));        // passes by
  EXPECT_FALSE(cube.sphere_cast(Vec3(0.5, 0.5, 2), 0.1, down, 0.8));      // too short
  EXPECT_EQ(*cube.sphere_cast(Vec3(0.5, 0.5, 1.05), 0.1, down, 5), 0.0);  // touching already
  EXPECT_FALSE(cube.sphere_cast(Vec3(0.5, 0.5, 2), 0.1, Vec3::Zero(), 5));

  const geometry::SurfaceQueries ball(testing::uv_sphere(0.3, 16, 24));
  std::mt19937 random(5);
  std::normal_distribution<double> g;
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    const Vec3 u = Vec3(g(random), g(random), g(random)).normalized();
    const Vec3 c = 0.25 * Vec3(g(random), g(random), g(random)) - 1.5 * u;
    const double r = 0.02 + 0.05 * std::abs(g(random));
    const auto t = ball.sphere_cast(c, r, u, 3.0);
    const double end = t ? *t : 3.0;
    if (t) {
      ++hits;
      EXPECT_NEAR(ball.closest(c + *t * u).distance, r, 1e-9);
    }
    for (double s = 0; s < end; s += 0.001)
      ASSERT_GT(ball.closest(c + s * u).distance, r - 1e-12) << i << " " << s;
  }
  EXPECT_GT(hits, 50);
}

// A tree of balls cast at a torus touches where the least of its balls' own casts says, by that ball; an
// independent computation, ball by ball.
TEST(SurfaceQueries, TreeCastsAgreeWithCastingEveryBall) {
  const geometry::SurfaceQueries torus(testing::torus(0.1, 0.03, 24, 32));
  std::mt19937 random(11);
  std::normal_distribution<double> g;
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    std::vector<geometry::Sphere> balls;
    for (int k = 0; k < 1 + i % 40; ++k)
      balls.push_back({0.02 * Vec3(g(random), g(random), g(random)), 0.001 + 0.005 * std::abs(g(random))});
    const std::vector<geometry::SphereNode> tree = geometry::sphere_tree(balls);
    const Eigen::Isometry3d pose =
        Eigen::Translation3d(0.2 * Vec3(g(random), g(random), g(random))) *
        Eigen::AngleAxisd(g(random), Vec3(g(random), g(random), g(random)).normalized());
    const Vec3 unit = (0.1 * Vec3(g(random), g(random), g(random)) - pose.translation()).normalized();
    double least = std::numeric_limits<double>::infinity();
    for (const geometry::Sphere& b : balls)
      least = std::min(least, torus.sphere_cast(pose * b.center, b.radius, unit, 0.5).value_or(least));
    const auto cast = torus.tree_cast(tree, pose, unit, 0.5);
    ASSERT_EQ(cast.has_value(), std::isfinite(least)) << i;
    if (!cast) continue;
    ++hits;
    ASSERT_EQ(cast->second, least) << i;
    const geometry::SphereNode& leaf = tree[cast->first];
    ASSERT_TRUE(leaf.leaf());
    ASSERT_EQ(torus.sphere_cast(pose * leaf.sphere.center, leaf.sphere.radius, unit, 0.5).value(), least)
        << i;
  }
  EXPECT_GT(hits, 50);
}

// The clearance bound of a ball: never above the clearance, within the slack of it, exact once the ball
// touches or overlaps the surface; from near and from far, with and without a hint.
TEST(SurfaceQueries, ClearanceBoundsAreLowerBoundsWithinTheSlack) {
  const geometry::SurfaceQueries mesh(testing::torus(0.1, 0.03, 24, 32));
  std::mt19937 random(9);
  std::normal_distribution<double> g;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 p = (i % 3 == 0 ? 2.0 : 0.15) * Vec3(g(random), g(random), g(random));
    const double r = 0.01 * std::abs(g(random));
    const double clearance = mesh.closest(p).distance - r;
    int hint = i % 2 ? -1 : i % 100;
    const double bound = mesh.clearance_bound(p, r, 0.25, hint);
    ASSERT_LE(bound, clearance + 1e-15) << i;
    if (clearance > 0) {
      ASSERT_GE(bound, 0.75 * clearance - 1e-15) << i;
    } else {
      ASSERT_NEAR(bound, clearance, 1e-15) << i;
    }
    ASSERT_GE(hint, 0);
  }
}

TEST(SurfaceQueries, SphereDistancesAndInsideTests) {
  const geometry::SurfaceQueries sphere(testing::uv_sphere(1.0, 64, 128));
  EXPECT_TRUE(sphere.closed());
  std::mt19937 random(5);
  std::normal_distribution<double> n;
  for (int i = 0; i < 500; ++i) {
    const Vec3 d = Vec3(n(random), n(random), n(random)).normalized();
    for (double r : {0.3, 0.9, 1.5}) {
      // The polyhedron lies within the chord sag (~1.2e-3 here) inside the unit sphere.
      EXPECT_NEAR(sphere.closest(r * d).distance, std::abs(1 - r), 1.3e-3);
      EXPECT_EQ(sphere.contains(r * d), r < 1);
      EXPECT_EQ(sphere.signed_distance(r * d) < 0, r < 1);
    }
  }
  EXPECT_THROW(geometry::SurfaceQueries(geometry::TriangleMesh{}), Error);
  geometry::TriangleMesh bad = testing::box(1, 1, 1);
  bad.triangles[0][0] = 99;
  EXPECT_THROW(geometry::SurfaceQueries{bad}, Error);
}

}  // namespace
}  // namespace graspkit::testing
