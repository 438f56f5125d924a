// Robots (SPEC §10): an arm — a kinematic chain with joint limits and collision capsules — standing at a base
// pose, with a hand mounted rigidly on its flange. Robots are data like hands: a JSON file gives the arm as a
// DH table (standard or Craig's modified convention) or as links and joints, its flange, a rest posture and a
// default hand; three ship (ur5e, panda, human).
#pragma once

#include "../hands/hand_model.h"
#include "../kinematics/kinematic_tree.h"

#include <string>
#include <vector>

namespace graspkit::grasp {

struct RobotModel {
  std::string name;
  KinematicTree arm;       // links[0] is the base link (it may rest on a table)
  int flange = -1;         // the link the hand is mounted on
  std::vector<int> chain;  // the joints from the base to the flange
  std::vector<int>
      variables;             // the chain's moving joints that follow none: the arm's joint values, base first
  std::vector<double> rest;  // the posture inverse kinematics prefers, one value per variable
  double reach = 0;          // no configuration puts the flange farther than this from the base origin
  /// A Universal Robots chain ("ik": "ur" in its file): d1, a2, a3, d4, d5, d6 of its DH table, what the
  /// closed-form inverse kinematics needs; empty: numeric inverse kinematics only.
  std::vector<double> ur_lengths;
  Pose base = Pose::Identity();  // where the base stands in the world
  HandModel hand;
  Pose mount = Pose::Identity();  // the palm in the flange frame: hand_pose = flange_pose · mount
  /// Where it stands by default, facing an object: this far from its centre (horizontally), this high above
  /// its lowest point (a person's shoulder above the table).
  double placement_distance = 0.45, placement_height = 0;

  /// Every joint value of the arm's tree from the variables (fixed joints 0, mimics applied).
  std::vector<double> joint_values(const std::vector<double>& variables) const;
  /// The arm's link poses in the world.
  std::vector<Pose> link_poses(const std::vector<double>& variables) const;
  /// The flange's pose in the world.
  Pose flange_pose(const std::vector<double>& variables) const;
};

/// A base pose on the floor plan: at (x, y, z), turned by `yaw` about the world z axis.
Pose base_pose(double x, double y, double z, double yaw);

/// Where `robot` stands by default to reach an object within `box`: its placement distance from the box's
/// centre along −x (side < 0) or +x (side > 0), its placement height above the box's bottom, facing the
/// object.
Pose facing_base(const RobotModel& robot, const geometry::BoundingBox& box, int side);

}  // namespace graspkit::grasp
