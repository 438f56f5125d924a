// Hands as data (SPEC §5): links with collision capsules and optional meshes, revolute and prismatic joints with
// limits and linear couplings (mimic), fingers with their driving joints, and the postures the planner tries
// (Barrett spreads, the human hand's τ). Loaded from a JSON description; three ship with graspkit.
#pragma once

#include "../geometry/triangle_mesh.h"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace graspkit::grasp {

using geometry::Vec3;
using Pose = Eigen::Isometry3d;

struct Capsule {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();  // segment ends in the link frame (equal for a sphere)
  double radius = 0;
};

struct Sphere {
  Vec3 center = Vec3::Zero();
  double radius = 0;
};

/// A node of a link's sphere tree: a leaf is one of the link's spheres, an inner node's sphere contains every leaf
/// below it.
struct SphereNode {
  Sphere sphere;
  int children[2] = {-1, -1};  // node indices; -1: a leaf
  bool leaf() const { return children[0] < 0; }
};

struct HandLink {
  std::string name;
  std::vector<Capsule> capsules;  // the collision geometry; it contains the mesh when there is one
  geometry::TriangleMesh mesh;    // what a viewer shows (link frame); empty: the capsules, tessellated
  std::vector<Sphere> spheres;    // cover the capsules (planner's proxies); made by the loader
  std::vector<SphereNode> tree;   // over `spheres`, root first: far from the object one sphere stands for many
  const Sphere& bound() const { return tree.front().sphere; }  // contains all of `spheres` (needs some)
};

enum class JointType { revolute, prismatic };

struct HandJoint {
  std::string name;
  int parent = -1, child = -1;  // link indices
  Pose origin = Pose::Identity();  // child frame at zero joint value, in the parent frame
  Vec3 axis = Vec3::UnitZ();       // unit, in the child frame
  JointType type = JointType::revolute;
  double lower = 0, upper = 0;
  int mimic = -1;  // value = multiplier · value[mimic] + offset when set
  double multiplier = 1, offset = 0;
};

/// A finger closes by its driving joint from `open` towards `closed`; its mimic joints follow.
struct Finger {
  std::string name;
  int joint = -1;           // driving joint
  int tip_joint = -1;       // the joint that moves the last link (breakaway drives it alone)
  std::vector<int> links;   // links the driving joint moves, base first
  double open = 0, closed = 0;
  bool active = true;       // contributes contacts (the human ring and little fingers do not)
  bool breakaway = false;   // once an inner link is stopped the tip link keeps closing (Barrett)
};

/// Fixed joint values and coupling ratios of one try (a Barrett spread, a human τ), and where it approaches from: a
/// pre-shaped pinch comes fingertips first, so its approach frame sits between the fingertips.
struct Posture {
  std::string name;
  std::vector<std::pair<int, double>> values;       // joint index, value (a finger's drive: where it starts)
  std::vector<std::pair<int, double>> multipliers;  // joint index, mimic multiplier
  Pose approach = Pose::Identity();                 // in the palm frame; the hand's unless the posture has its own
};

enum class ContactModel {
  closing_fingers,  // articulated fingers closed until contact (paper §III.B, Barrett and human hand)
  gripper3,         // rays and a circle place the fingertips (paper §III.A, SPEC §5)
};

struct Gripper3Geometry {
  double separation = 0.04;    // between the two fingertips of one finger
  double tip_radius = 0.0042;
  double min_opening = 0.01005, max_opening = 0.075007;  // between opposing fingertip surfaces
  double finger_length = 0.05;  // from the palm face to the fingertip centres
  double pregrasp_margin = 0.01;  // how much wider than the object the fingertips open (each side) before closing
};

struct HandModel {
  std::string name;
  ContactModel contact_model = ContactModel::closing_fingers;
  std::vector<HandLink> links;    // links[0] is the palm, the root
  std::vector<HandJoint> joints;  // parents before children
  std::vector<Finger> fingers;
  std::vector<Posture> postures;  // at least one
  /// The approach frame in the palm frame: origin at the middle of the palm face, z out of the palm.
  Pose approach = Pose::Identity();
  std::vector<double> standoffs;  // palm face to object along the approach (closing_fingers)
  int rotations = 8;                // grasp frames about each approach axis (the planner's default)
  std::vector<double> displacements{-0.25, 0.25};  // frame offsets along the axes, fractions of the extent
  std::size_t patience = 40;  // the planner's default stop (PlannerOptions::patience); 0: every candidate
  Gripper3Geometry gripper3;

  int link_index(const std::string& name) const;  // -1 if absent
  int joint_index(const std::string& name) const;
  /// Joint values of a posture with every finger open.
  std::vector<double> open_configuration(const Posture& posture) const;
  /// Recomputes the mimic joints from the joints they follow (posture's ratios).
  void apply_mimics(const Posture& posture, std::vector<double>& values) const;
  /// Every link's pose in the world, the palm at `palm`.
  std::vector<Pose> link_poses(const Pose& palm, const std::vector<double>& values) const;
  void link_poses(const Pose& palm, const std::vector<double>& values, std::vector<Pose>& poses) const;
  /// Updates only the children of `joints` (parents first, as chain_to gives them) in `poses`, which holds the
  /// palm pose (or older poses) elsewhere: what one finger's motion needs.
  void chain_poses(const Pose& palm, const std::vector<double>& values, const std::vector<int>& joints,
                   std::vector<Pose>& poses) const;
  /// The joints from the palm to `link`, palm first.
  std::vector<int> chain_to(int link) const;
};

/// Reads a hand description. `name_or_path` is a file, or the name of a shipped hand (gripper3, barrett, human)
/// looked up in $GRASPKIT_HANDS, then the source tree, then the installed share/graspkit/hands. `scale`
/// multiplies every length (the human hand's reference length is 0.19 m). Throws graspkit::Error naming the
/// file and the problem.
HandModel load_hand(const std::string& name_or_path, double scale = 1.0);

/// The names of the shipped hands.
std::vector<std::string> shipped_hands();

/// A link's shape posed in the world (its mesh, or its capsules tessellated).
geometry::TriangleMesh posed_link_mesh(const HandLink& link, const Pose& pose);

/// The world-frame collision spheres of a posed hand (to plan a second hand around the first).
std::vector<Sphere> posed_spheres(const HandModel& hand, const std::vector<Pose>& link_poses);

}  // namespace graspkit::grasp
