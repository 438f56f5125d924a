// A bounding-volume hierarchy over a mesh's triangles for nearest-point and "anything within r" queries in
// plain double arithmetic. CGAL's AABB tree answers these too, but through a k-d tree hint and generic
// traits: about 10k instructions a query on an 80-triangle mesh, 60% of a Barrett plan. Distances are
// constructions, not predicates, so rounding is all they can suffer.
#pragma once

#include "../surface_queries.h"
#include "huge_pages.h"

#include <limits>
#include <vector>

namespace graspkit::geometry::detail {

class TriangleBvh {
 public:
  void build(const TriangleMesh& mesh);
  /// The nearest surface point; `hint` (a triangle, or -1) seeds the search radius.
  ClosestPoint closest(const Vec3& p, int hint = -1) const;
  /// A lower bound of the clearance (distance − radius) of the ball at p, and the nearest triangle seen:
  /// exact when the ball touches or overlaps the surface, else at least (1 − slack) times the clearance or at
  /// least `enough`.
  std::pair<double, int> clearance_bound(const Vec3& p, double radius, double slack, int hint = -1,
                                         double enough = std::numeric_limits<double>::infinity()) const;
  /// Whether some triangle comes strictly closer than `radius` to p.
  bool any_within(const Vec3& p, double radius) const;
  /// The first triangle the ray origin + t·unit meets with 0 < t ≤ max_t (Möller–Trumbore, edges inclusive so
  /// that no ray slips between two triangles): its triangle (-1 if none) and t. With a radius, the first
  /// triangle the ball of that radius moving along the ray touches, 0 ≤ t ≤ max_t (0: it touches one at the
  /// start).
  std::pair<int, double> first_hit(const Vec3& origin, const Vec3& unit, double max_t,
                                   double radius = 0) const;
  /// The first touch of a tree of balls placed by `pose` and moving along `unit`, 0 ≤ t ≤ max_t: the touching
  /// leaf (-1 if none) and t (SurfaceQueries::tree_cast).
  std::pair<int, double> tree_cast(const std::vector<SphereNode>& tree, const Eigen::Isometry3d& pose,
                                   const Vec3& unit, double max_t) const;

 private:
  struct Node {
    Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
    int first = 0, count = 0;  // a leaf's triangles in order_[first, first + count); count 0: children
    int right = 0;             // an inner node's second child (the first follows it)
  };
  struct Corners {
    Vec3 a, b, c;
  };
  template <typename T>
  using Array = std::vector<T, HugePageAllocator<T>>;
  Array<Node> nodes_;
  Array<Corners> triangles_;   // in leaf order
  std::vector<int> order_;     // leaf order -> mesh triangle
  std::vector<int> position_;  // mesh triangle -> leaf order

  int build_node(int first, int count, const Array<Vec3>& centroids);
};

}  // namespace graspkit::geometry::detail
