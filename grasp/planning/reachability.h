// The arm behind the hand: a reachability filter tells the planner whether an arm can carry the palm to a
// pose, within its joint limits and with none of its links in the object, the environment or another robot.
#pragma once

#include "../kinematics/hand_collision.h"
#include "../kinematics/kinematic_tree.h"

#include <optional>
#include <vector>

namespace graspkit::grasp {

struct ArmConfiguration {
  std::vector<double> joints;      // the arm's joint values, base first (for a robot: RobotModel::variables)
  Pose flange = Pose::Identity();  // in the world
};

/// Implemented by RobotReach (robot_reach.h); a caller may plug in its own (another solver, a learnt model).
class ReachabilityFilter {
 public:
  virtual ~ReachabilityFilter() = default;
  /// A cheap necessary test, asked before the fingers close: false when no configuration can put the palm
  /// there.
  virtual bool may_reach(const Pose& palm) const = 0;
  /// A configuration that puts the palm at `palm` with every joint within its limits and no arm link entering
  /// `world` (the object beyond its tolerance, the obstacles), or nothing. Called from several threads at
  /// once, and must answer the same for the same pose whatever the thread.
  virtual std::optional<ArmConfiguration> reach(const Pose& palm, const CollisionWorld& world) const = 0;
  /// Whether a configuration within the limits puts the palm at `palm`, collisions aside, as far as a quick
  /// search tells (the planner probes orientations with it to visit likely reachable candidates first).
  virtual bool reachable(const Pose& palm) const = 0;
  /// Directions (unit, world) along which the hand most easily approaches a target at `point`: sampled
  /// besides the inertial axes, and first. None by default.
  virtual std::vector<Vec3> approach_directions(const Vec3& /*point*/) const { return {}; }
};

}  // namespace graspkit::grasp
