// Reachability by a robot (SPEC §10): inverse kinematics of the flange pose that puts the palm where the
// planner wants it, then the arm's links tested against the object, the environment and the other robot. The
// base link may stand on the environment (an arm on a table).
#pragma once

#include "../planning/reachability.h"
#include "inverse_kinematics.h"
#include "robot_model.h"

#include <optional>
#include <vector>

namespace graspkit::grasp {

class RobotReach : public ReachabilityFilter {
 public:
  /// Keeps `robot`.
  explicit RobotReach(const RobotModel& robot, const IkOptions& options = {});

  /// Whether the flange would be within the arm's reach of its base.
  bool may_reach(const Pose& palm) const override;
  std::optional<ArmConfiguration> reach(const Pose& palm, const CollisionWorld& world) const override;
  bool reachable(const Pose& palm) const override;
  /// Towards the point from the base (horizontally), from above, and between the two: how an arm or a person
  /// reaches for something in front of them.
  std::vector<Vec3> approach_directions(const Vec3& point) const override;
  /// Whether the arm's links, posed, keep out of `world`.
  bool arm_clear(const std::vector<Pose>& arm_poses, const CollisionWorld& world) const;

  const RobotModel& robot() const { return robot_; }

 private:
  const RobotModel& robot_;
  InverseKinematics ik_;
  InverseKinematics probe_;  // quick: two starts, no fallback (reachable())
  Pose mount_inverse_;
  std::vector<bool> standing_;  // the base and what is fixed to it: they may rest on the table
};

/// A robot holding a grasp: its arm's and its hand's links, posed in the world.
struct PosedRobot {
  const RobotModel* robot = nullptr;
  std::vector<Pose> arm;   // RobotModel::arm.links
  std::vector<Pose> hand;  // RobotModel::hand.links
  PosedRobot(const RobotModel& robot, const ArmConfiguration& arm, const std::vector<double>& hand_joints);
  /// Every collision sphere, grown by `margin` (what another robot must keep clear of, and by how much).
  std::vector<Sphere> spheres(double margin = 0) const;
};

/// The least distance between a link of one robot and a link of the other, by their collision spheres (those
/// the planner keeps apart: within half a millimetre outside the capsules they cover, or a URDF link's
/// proxies).
double clearance(const PosedRobot& a, const PosedRobot& b);

}  // namespace graspkit::grasp
