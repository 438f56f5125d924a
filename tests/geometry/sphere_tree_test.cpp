// Bounding-ball trees (geometry/sphere_tree.h): every inner ball contains the balls of the leaves below it,
// the leaves are the input balls (reordered), and a gap is the distance between surfaces.
#include <graspkit/geometry/sphere_tree.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace graspkit::testing {
namespace {

using geometry::Sphere;
using geometry::SphereNode;
using geometry::Vec3;

TEST(SphereTree, InnerBallsContainTheirLeavesAndTheLeavesAreTheBalls) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> radius(0.001, 0.02);
  for (const int n : {1, 2, 3, 17, 400}) {
    std::vector<Sphere> balls;
    for (int i = 0; i < n; ++i)
      balls.push_back({Vec3(0.1 * gauss(rng), 0.03 * gauss(rng), 0.01 * gauss(rng)), radius(rng)});
    std::vector<Sphere> reordered = balls;
    const std::vector<SphereNode> tree = geometry::sphere_tree(reordered);
    ASSERT_FALSE(tree.empty());
    std::vector<Sphere> leaves;
    for (const SphereNode& node : tree) {
      if (node.leaf()) {
        leaves.push_back(node.sphere);
        continue;
      }
      std::vector<int> below(std::begin(node.children), std::end(node.children));
      while (!below.empty()) {
        const SphereNode& b = tree[std::size_t(below.back())];
        below.pop_back();
        if (!b.leaf()) {
          below.insert(below.end(), std::begin(b.children), std::end(b.children));
          continue;
        }
        EXPECT_LE((b.sphere.center - node.sphere.center).norm() + b.sphere.radius,
                  node.sphere.radius + 1e-15);
      }
    }
    const auto order = [](const Sphere& a, const Sphere& b) {
      return std::lexicographical_compare(a.center.data(), a.center.data() + 3, b.center.data(),
                                          b.center.data() + 3);
    };
    std::sort(leaves.begin(), leaves.end(), order);
    std::sort(balls.begin(), balls.end(), order);
    ASSERT_EQ(leaves.size(), balls.size());
    for (std::size_t i = 0; i < balls.size(); ++i) {
      EXPECT_EQ(leaves[i].center, balls[i].center);
      EXPECT_EQ(leaves[i].radius, balls[i].radius);
    }
    EXPECT_EQ(reordered.size(), balls.size());
  }
}

TEST(SphereTree, AGapIsTheDistanceBetweenSurfaces) {
  EXPECT_EQ(geometry::gap({Vec3(0, 0, 0), 1}, {Vec3(3, 4, 0), 1.5}), 2.5);
  EXPECT_EQ(geometry::gap({Vec3(0, 0, 0), 1}, {Vec3(1, 0, 0), 0.5}), -0.5);
}

}  // namespace
}  // namespace graspkit::testing
