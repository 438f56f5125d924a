// The arm behind the hand: a reachability filter tells the planner whether an arm can carry the palm to a pose,
// within its joint limits and with none of its links in the object, the environment or another robot.
#pragma once

#include "hand_collision.h"
#include "kinematic_tree.h"

#include <optional>
#include <vector>

namespace graspkit::grasp {

struct ArmConfiguration {
  std::vector<double> joints;      // every joint of the arm's tree
  Pose flange = Pose::Identity();  // in the world
};

/// Implemented by RobotReach (robot_reach.h); a caller may plug in its own (another solver, a learnt model).
class ReachabilityFilter {
 public:
  virtual ~ReachabilityFilter() = default;
  /// A cheap necessary test, asked before the fingers close: false when no configuration can put the palm there.
  virtual bool may_reach(const Pose& palm) const = 0;
  /// A configuration that puts the palm at `palm` with every joint within its limits and no arm link entering
  /// `world` (the object beyond its tolerance, the obstacles), or nothing. Called from several threads at once,
  /// and must answer the same for the same pose whatever the thread.
  virtual std::optional<ArmConfiguration> reach(const Pose& palm, const CollisionWorld& world) const = 0;
};

}  // namespace graspkit::grasp
