// Convex hull of a small set of points in 6D (the grasp wrench space), by Quickhull with exact predicates,
// and the distance from the origin to its boundary (the Ferrari–Canny ε).
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace graspkit::geometry {

using Point6 = Eigen::Matrix<double, 6, 1>;

enum class HullStatus {
  full,  // the points span 6D: a proper hull
  flat,  // they lie in a hyperplane or lower (within 1e-12 of their extent), or there are fewer than 7
};

/// Reusable: build once, call compute() many times; memory is kept between calls. Not thread-safe itself, but
/// holds no global state, so one per thread is.
class ConvexHull6 {
 public:
  ConvexHull6();
  ~ConvexHull6();
  ConvexHull6(ConvexHull6&&) noexcept;
  ConvexHull6& operator=(ConvexHull6&&) noexcept;

  /// Quickhull with certified predicates: a point is above, below or on a facet's hyperplane only where the
  /// filtered evaluation can tell, and "on" (not a hull vertex) within the filter's error bound, about 1e-14
  /// of the points' extent: the cone edges of one contact lie on a common plane but for rounding, and keeping
  /// them apart would only make slivers. Should that make a step's horizon inconsistent, the hull is built
  /// again with exact predicates throughout (long double, then CGAL::Mpzf). Exact duplicates are merged
  /// first; more than 65535 distinct points throw graspkit::Error.
  HullStatus compute(const std::vector<Point6>& points) { return compute(points, false); }
  /// The same with exact predicates from the start (slower; for tests and for callers who want no filter).
  HullStatus compute(const std::vector<Point6>& points, bool exact_predicates);
  /// Only as much of the hull as decides the origin: the facet nearest it is refined first, and the work
  /// stops once that facet is certain to be a facet of the hull. contains_origin_strictly, origin_depth and
  /// nearest_facet_direction then answer exactly as after compute(); volume throws and facet_count counts the
  /// unfinished polytope's facets (complete() is false) unless the hull had to be finished anyway.
  /// With `give_up_at`, the work also stops once the depth is certainly at most it (the origin inside or
  /// not): some refined facet's unit normal u along which no point reaches beyond it bounds the depth by max
  /// u·p. Then gave_up() is true and nothing else is answered; what a planner keeping only grasps above a
  /// threshold needs.
  HullStatus compute_around_origin(const std::vector<Point6>& points,
                                   double give_up_at = -std::numeric_limits<double>::infinity());
  bool gave_up() const;
  bool complete() const;

  /// Is the origin strictly inside, certainly? False for a flat hull, and where the origin lies on a facet's
  /// hyperplane to within the filter's bound.
  bool contains_origin_strictly() const;
  /// Distance from the origin to the nearest facet (when it is inside): the hyperplane distance where the
  /// facet's normal is well conditioned, else the distance to the facet simplex, which is robust for slivers.
  double origin_depth() const;
  /// Unit outward normal of the facet nearest the origin by hyperplane distance (zero without a full hull):
  /// every unit u bounds the depth from above by the largest u·p, so callers reuse it to prune.
  Point6 nearest_facet_direction() const;
  /// Throws graspkit::Error when the hull is not complete().
  double volume() const;
  std::size_t facet_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspkit::geometry
