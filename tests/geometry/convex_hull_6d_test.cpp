// The 6D hull on polytopes with known answers, in both predicate modes, and against qhull.
#include <graspkit/common/error.h>
#include <graspkit/geometry/convex_hull_6d.h>

#include "support/qhull_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace graspkit::testing {
namespace {

using geometry::ConvexHull6;
using geometry::HullStatus;
using geometry::Point6;

class BothModes : public ::testing::TestWithParam<bool> {};

TEST_P(BothModes, HypercubeWithItsManyCoplanarPoints) {
  // 64 corners of [-1, 1]^6: every facet holds 32 of them exactly.
  std::vector<Point6> corners;
  for (int m = 0; m < 64; ++m) {
    Point6 p;
    for (int k = 0; k < 6; ++k) p[k] = m >> k & 1 ? 1.0 : -1.0;
    corners.push_back(p);
  }
  ConvexHull6 hull;
  ASSERT_EQ(hull.compute(corners, GetParam()), HullStatus::full);
  EXPECT_TRUE(hull.contains_origin_strictly());
  EXPECT_NEAR(hull.origin_depth(), 1.0, 1e-15);
  EXPECT_NEAR(hull.volume(), 64.0, 1e-12);
}

TEST_P(BothModes, CrossPolytope) {
  std::vector<Point6> points;
  for (int k = 0; k < 6; ++k)
    for (double s : {1.0, -1.0}) points.push_back(s * Point6::Unit(k));
  ConvexHull6 hull;
  ASSERT_EQ(hull.compute(points, GetParam()), HullStatus::full);
  EXPECT_EQ(hull.facet_count(), 64u);
  EXPECT_NEAR(hull.origin_depth(), 1 / std::sqrt(6.0), 1e-15);
  EXPECT_NEAR(hull.volume(), 64.0 / 720.0, 1e-15);
  // Scaled by 6 and moved by (1, ..., 1): the origin lies exactly on the facet x1 + ... + x6 = 0.
  for (auto& p : points) p = 6 * p + Point6::Ones();
  ASSERT_EQ(hull.compute(points, GetParam()), HullStatus::full);
  EXPECT_FALSE(hull.contains_origin_strictly());
}

TEST_P(BothModes, RandomCloudsMatchQhull) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss;
  ConvexHull6 hull;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Point6> points(10 + trial * 3);
    for (auto& p : points)
      for (int k = 0; k < 6; ++k) p[k] = gauss(rng) + (trial % 3 == 0 ? 1.5 : 0.0);
    ASSERT_EQ(hull.compute(points, GetParam()), HullStatus::full);
    const auto reference = qhull_epsilon(points);
    EXPECT_NEAR(hull.volume(), reference.volume, 1e-9 * reference.volume);
    EXPECT_EQ(hull.contains_origin_strictly(), reference.status == "ok");
    if (reference.status == "ok") {
      EXPECT_NEAR(hull.origin_depth(), reference.epsilon, 1e-9 * reference.epsilon);
    }
  }
}

// Random clouds, some around the origin and some beside it: the hull steered to the origin stops early and
// still decides the origin and its depth as qhull does.
TEST(ConvexHull6, AroundTheOriginDecidesAsTheWholeHull) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gauss;
  ConvexHull6 hull;
  int early = 0, inside = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<Point6> points(12 + trial);
    for (auto& p : points)
      for (int k = 0; k < 6; ++k) p[k] = gauss(rng) + (trial % 4 == 0 ? 1.2 : 0.0);
    ASSERT_EQ(hull.compute_around_origin(points), HullStatus::full);
    early += !hull.complete();
    const auto reference = qhull_epsilon(points);
    ASSERT_EQ(hull.contains_origin_strictly(), reference.status == "ok") << trial;
    if (reference.status == "ok") {
      ++inside;
      EXPECT_NEAR(hull.origin_depth(), reference.epsilon, 1e-9 * reference.epsilon) << trial;
    }
    if (!hull.complete()) {
      EXPECT_THROW(hull.volume(), Error);
    }
  }
  EXPECT_GT(early, 40) << "it should stop early on most clouds";
  EXPECT_GT(inside, 20);
}

INSTANTIATE_TEST_SUITE_P(Predicates, BothModes, ::testing::Values(false, true),
                         [](const auto& test) { return test.param ? "exact" : "filtered"; });

TEST(ConvexHull6, FlatAndTooFewPoints) {
  std::vector<Point6> flat;
  std::mt19937_64 rng(9);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 30; ++i) {
    Point6 p;
    for (int k = 0; k < 5; ++k) p[k] = gauss(rng);
    p[5] = 0.25;  // all in a hyperplane
    flat.push_back(p);
  }
  ConvexHull6 hull;
  EXPECT_EQ(hull.compute(flat), HullStatus::flat);
  EXPECT_FALSE(hull.contains_origin_strictly());
  EXPECT_EQ(hull.compute(std::vector<Point6>(6, Point6::Ones())), HullStatus::flat);
  // Seven points of which two coincide: six distinct.
  std::vector<Point6> seven;
  for (int k = 0; k < 6; ++k) seven.push_back(Point6::Unit(k));
  seven.push_back(Point6::Unit(0));
  EXPECT_EQ(hull.compute(seven), HullStatus::flat);
}

}  // namespace
}  // namespace graspkit::testing
