#include "sphere_tree.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace graspkit::geometry {
namespace {

// Median split along the longest extent of the centres; returns the node index.
int build_sphere_tree(std::vector<Sphere>& spheres, int begin, int end, std::vector<SphereNode>& tree) {
  Eigen::AlignedBox3d box;
  for (int i = begin; i < end; ++i) box.extend(spheres[i].center);
  const int node = int(tree.size());
  tree.emplace_back();
  Sphere bound{end - begin == 1 ? spheres[begin].center : box.center(), 0.0};
  for (int i = begin; i < end; ++i)
    bound.radius = std::max(bound.radius, (spheres[i].center - bound.center).norm() + spheres[i].radius);
  tree[node].sphere = bound;
  if (end - begin == 1) return node;
  int axis = 0;
  box.sizes().maxCoeff(&axis);
  const int middle = (begin + end) / 2;
  std::nth_element(spheres.begin() + begin, spheres.begin() + middle, spheres.begin() + end,
                   [axis](const Sphere& a, const Sphere& b) { return a.center[axis] < b.center[axis]; });
  const int left = build_sphere_tree(spheres, begin, middle, tree);
  const int right = build_sphere_tree(spheres, middle, end, tree);
  tree[node].children[0] = left;
  tree[node].children[1] = right;
  return node;
}

}  // namespace

std::vector<SphereNode> sphere_tree(std::vector<Sphere>& spheres) {
  std::vector<SphereNode> tree;
  if (!spheres.empty()) build_sphere_tree(spheres, 0, int(spheres.size()), tree);
  return tree;
}

}  // namespace graspkit::geometry
