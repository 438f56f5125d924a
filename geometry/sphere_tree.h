// Balls and bounding-ball trees: the collision proxies of hands and robots, and what the surface queries
// sweep (SurfaceQueries::tree_cast).
#pragma once

#include "triangle_mesh.h"

#include <vector>

namespace graspkit::geometry {

struct Sphere {
  Vec3 center = Vec3::Zero();
  double radius = 0;
};

/// The distance between two spheres' surfaces (negative: they overlap by that much).
inline double gap(const Sphere& a, const Sphere& b) {
  return (a.center - b.center).norm() - a.radius - b.radius;
}

/// A node of a sphere tree: a leaf is one of the spheres, an inner node's sphere contains every leaf below
/// it.
struct SphereNode {
  Sphere sphere;
  int children[2] = {-1, -1};  // node indices; -1: a leaf
  bool leaf() const { return children[0] < 0; }
};

/// A tree over `spheres` (reordered so that each node's leaves are consecutive), root first: the median split
/// along the longest extent of the centres; each inner node's sphere contains its leaves, a leaf is one
/// sphere.
std::vector<SphereNode> sphere_tree(std::vector<Sphere>& spheres);

}  // namespace graspkit::geometry
