// Ray shooting, nearest points, ball tests and inside tests on a triangle mesh, behind a CGAL-free interface:
// the grasp planner asks these millions of times. The first three go through graspkit's own bounding-volume
// hierarchy (detail/triangle_bvh.h); the inside test is CGAL's, exact.
#pragma once

#include "sphere_tree.h"
#include "triangle_mesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

namespace graspkit::geometry {

struct RayHit {
  double t = 0;  // distance along the unit direction
  Vec3 point = Vec3::Zero();
  int triangle = -1;
  Vec3 normal = Vec3::UnitZ();  // the triangle's unit outward normal
};

struct ClosestPoint {
  Vec3 point = Vec3::Zero();
  double distance = 0;
  int triangle = -1;
};

/// Queries on one mesh. The hierarchy is built once (O(n log n)); every query is thread-safe (const).
class SurfaceQueries {
 public:
  /// Throws graspkit::Error for an empty mesh, non-finite vertices or bad indices. The exact inside test
  /// (contains, closed) builds CGAL's structures on first use and needs a valid polygon mesh then.
  explicit SurfaceQueries(TriangleMesh mesh);
  ~SurfaceQueries();
  SurfaceQueries(SurfaceQueries&&) noexcept;
  SurfaceQueries& operator=(SurfaceQueries&&) noexcept;

  const TriangleMesh& mesh() const;
  const BoundingBox& bounds() const;  // of the vertices the triangles use
  /// Whether every edge has two triangles: only then do inside and outside mean anything (builds CGAL's
  /// structures, like contains()).
  bool closed() const;
  /// Unit outward normal of triangle `t` (zero for a zero-area triangle).
  const Vec3& normal(int t) const;

  /// The first surface point on origin + t·direction with 0 < t ≤ max_t (direction need not be unit).
  std::optional<RayHit> first_hit(const Vec3& origin, const Vec3& direction, double max_t) const;
  /// How far the ball of `radius` > 0 at `center` moves along `direction` before it touches the surface: 0 if
  /// it touches already, empty if it stays clear up to max_t.
  std::optional<double> sphere_cast(const Vec3& center, double radius, const Vec3& direction,
                                    double max_t) const;
  /// The same for a tree of balls placed by `pose` (a link's proxies translating with it), exactly and at
  /// once: the leaf that touches first and how far the tree moved (0: one touches already), empty if every
  /// ball stays clear up to max_t. The tree and the surface are opened together near the first touch only.
  std::optional<std::pair<int, double>> tree_cast(const std::vector<SphereNode>& tree,
                                                  const Eigen::Isometry3d& pose, const Vec3& direction,
                                                  double max_t) const;
  /// The nearest surface point; `hint`, a triangle near p (say, the answer for a point close by), speeds it
  /// up.
  ClosestPoint closest(const Vec3& p, int hint = -1) const;
  /// A lower bound of the clearance (distance − radius) of a ball, for conservative advancement: exact when
  /// the ball touches or overlaps the surface, else at least (1 − slack) times the clearance; far balls cost
  /// a few box tests instead of a nearest-point search. `hint` as for closest(), updated to the nearest
  /// triangle seen. A caller that needs to know only that the clearance is at least `enough` gets any bound
  /// beyond it sooner.
  double clearance_bound(const Vec3& center, double radius, double slack, int& hint,
                         double enough = std::numeric_limits<double>::infinity()) const;
  /// Whether some triangle comes strictly closer than `radius` to `center` (stops at the first one).
  bool intersects_ball(const Vec3& center, double radius) const;
  /// Whether p is inside the closed surface or on it (exact ray parity with re-shooting on degeneracies);
  /// false for every point when the surface is open.
  bool contains(const Vec3& p) const;
  /// Positive outside, negative inside.
  double signed_distance(const Vec3& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// How far a point moving from `origin` along the unit `direction` travels before it enters the ball of
/// `radius` around `center`: 0 if it starts inside, infinity if it does not enter within `limit`. (A sphere
/// of radius r moving against one of radius R is its centre against the ball of radius r + R.)
inline double ray_ball_entry(const Vec3& origin, const Vec3& direction, const Vec3& center, double radius,
                             double limit) {
  const Vec3 m = origin - center;
  const double b = m.dot(direction), k = m.squaredNorm() - radius * radius;
  const double never = std::numeric_limits<double>::infinity();
  if (k > 0 && b > 0) return never;
  const double disc = b * b - k;
  if (disc < 0) return never;
  const double t = std::max(0.0, -b - std::sqrt(disc));
  return t <= limit ? t : never;
}

}  // namespace graspkit::geometry
