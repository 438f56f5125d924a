// What a hand must not enter: the object (up to a contact tolerance), the environment's meshes and the
// spheres of another posed hand or robot. The hand is its links' covering spheres, so each test is one
// closest-point query per sphere; obstacle spheres stand in a sphere tree, so a query far from a robot costs
// a few tests.
#pragma once

#include "../../geometry/surface_queries.h"
#include "kinematic_tree.h"

#include <limits>
#include <vector>

namespace graspkit::grasp {

struct Obstacles {
  std::vector<const geometry::SurfaceQueries*> meshes;  // a table, a shelf (not owned)
  std::vector<Sphere> spheres;  // e.g. another hand: posed_spheres(), a robot: PosedRobot
  /// A sphere tree over spheres[0, tree_spheres) (add_spheres builds it); spheres after those are tested one
  /// by one.
  std::vector<SphereNode> tree;
  std::size_t tree_spheres = 0;
  /// Appends spheres and builds the tree over all of them (reordering them).
  void add_spheres(const std::vector<Sphere>& more);
};

struct CollisionWorld {
  const geometry::SurfaceQueries* object = nullptr;
  Obstacles obstacles;
  double object_tolerance = 1e-3;   // how deep a link may enter the object (the contact's compliance)
  double obstacle_tolerance = 0.0;  // how deep into an obstacle

  /// Clearance of a sphere from the object and from the obstacles (negative: it enters that deep): lower
  /// bounds within a quarter of it (exact once the sphere touches), what conservative advancement needs.
  /// Distances are unsigned: a sphere buried whole would pass, so callers test one point of the hand with
  /// inside_obstacle() (and approach the object from outside). The hand's spheres overlap in a connected
  /// chain, so if one point is outside and no sphere crosses a surface, all are outside. `hint`: the nearest
  /// triangle of a nearby earlier query (-1 if none), updated to this one's.
  double object_gap(const Sphere& s, int& hint) const;
  /// The same for the obstacles, without a hint. A caller that needs to know only that the gap is at least
  /// `enough` (conservative advancement, when the object is nearer) gets a bound of at least that sooner.
  double obstacle_gap(const Sphere& s, double enough = std::numeric_limits<double>::infinity()) const;
  bool inside_obstacle(const Vec3& p) const;
  /// How far the sphere moves along `unit` before it touches an obstacle (max_t if it stays clear).
  double obstacle_sweep(const Sphere& s, const Vec3& unit, double max_t) const;
  /// How far a link's sphere tree, placed by `pose`, moves along the unit `direction` before a leaf touches
  /// the object (`object`, by leaf `leaf`) and before one touches an obstacle (`obstacle`, counted only when
  /// it comes first); infinity for what stays clear up to max_t. Exact: a jaw that slides touches there.
  struct TreeSweep {
    double object = std::numeric_limits<double>::infinity();
    int leaf = -1;
    double obstacle = std::numeric_limits<double>::infinity();
  };
  TreeSweep sweep_tree(const std::vector<SphereNode>& tree, const Pose& pose, const Vec3& unit,
                       double max_t) const;
  /// Whether every leaf of a posed sphere tree respects both tolerances (admits()).
  bool admits_tree(const std::vector<SphereNode>& tree, const Pose& pose) const;
  /// Whether the sphere respects both tolerances (`meshes`: the obstacle meshes too, not only their spheres).
  bool admits(const Sphere& s, bool meshes = true) const;
};

}  // namespace graspkit::grasp
