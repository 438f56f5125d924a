// Kinematic trees, shared by hands and arms: links with collision capsules (covered by spheres for the
// planner's queries) and optional meshes; revolute, prismatic and fixed joints with limits and linear
// couplings (URDF's mimic); forward kinematics and Jacobians. Frames follow URDF: a joint places its child
// link at parent · origin · motion(value), the motion a turn about or a slide along the joint's axis (child
// frame).
#pragma once

#include "../../geometry/sphere_tree.h"
#include "../../geometry/triangle_mesh.h"

#include <Eigen/Geometry>

#include <string>
#include <utility>
#include <vector>

namespace graspkit::grasp {

using geometry::Vec3;
using Pose = Eigen::Isometry3d;

struct Capsule {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();  // segment ends in the link frame (equal for a sphere)
  double radius = 0;
};

using geometry::gap;
using geometry::Sphere;
using geometry::sphere_tree;
using geometry::SphereNode;

struct Link {
  std::string name;
  std::vector<Capsule> capsules;  // the collision geometry; it contains the mesh when there is one
  geometry::TriangleMesh mesh;    // what a viewer shows (link frame); empty: the capsules, tessellated
  std::vector<Sphere> spheres;    // cover the capsules (planner's proxies); made by cover_with_spheres()
  std::vector<SphereNode> tree;  // over `spheres`, root first: far from the object one sphere stands for many
  const Sphere& bound() const { return tree.front().sphere; }  // contains all of `spheres` (needs some)
};

/// Covers the link's capsules with spheres that stand out of them by at most min(0.5 mm, radius / 4), and
/// builds their tree. Call it again after changing the capsules.
void cover_with_spheres(Link& link);

enum class JointType { revolute, prismatic, fixed };

struct Joint {
  std::string name;
  int parent = -1, child = -1;     // link indices
  Pose origin = Pose::Identity();  // child frame at zero joint value, in the parent frame
  Vec3 axis = Vec3::UnitZ();       // unit, in the child frame
  JointType type = JointType::revolute;
  double lower = 0, upper = 0;  // a fixed joint's are 0
  int mimic = -1;  // value = multiplier · value[mimic] + offset when set (it may follow a joint that follows)
  double multiplier = 1, offset = 0;
  bool continuous =
      false;  // URDF's continuous: a revolute joint whose limits [-2π, 2π] the file does not state
  /// The most force (N, prismatic) or torque (N·m, revolute) its drive exerts: URDF's <limit effort>, a hand
  /// file's "effort"; 0 where the description does not say (the physics test then takes a default).
  double effort = 0;
};

/// Coupling ratios that replace some joints' mimic multipliers (a hand posture's τ): joint index, multiplier.
using MimicRatios = std::vector<std::pair<int, double>>;

struct KinematicTree {
  std::vector<Link> links;    // links[0] is the root
  std::vector<Joint> joints;  // parents before children; each link but the root is the child of one joint

  int link_index(const std::string& name) const;  // -1 if absent
  int joint_index(const std::string& name) const;
  /// Recomputes the mimic joints from the joints they follow.
  void apply_mimics(std::vector<double>& values, const MimicRatios& ratios = {}) const;
  /// Every link's pose in the world, the root at `root`.
  std::vector<Pose> link_poses(const Pose& root, const std::vector<double>& values) const;
  void link_poses(const Pose& root, const std::vector<double>& values, std::vector<Pose>& poses) const;
  /// Updates only the children of `chain` (parents first, as chain_to gives them) in `poses`, which holds the
  /// root pose (or older poses) elsewhere: what the motion of one finger needs.
  void chain_poses(const Pose& root, const std::vector<double>& values, const std::vector<int>& chain,
                   std::vector<Pose>& poses) const;
  /// The joints from the root to `link`, root first.
  std::vector<int> chain_to(int link) const;
  /// Whether joint `k` follows joint `joint` by mimic relations (directly or by way of others).
  bool follows(int k, int joint) const;
  /// The links joint `joint` moves: its child and every descendant, and those of the joints that follow it (a
  /// parallel gripper's second jaw), parents first.
  std::vector<int> moved_links(int joint) const;
  /// A joint whose mimic relations run round in a cycle, or -1 (loaders refuse such trees).
  int mimic_cycle() const;
  /// The world-frame twist of a point fixed in the last link of `chain` per unit rate of each joint of
  /// `chain`: column c is [linear velocity of `point`; angular velocity] for joint chain[c] (a fixed joint's
  /// is zero). `poses` are the links' world poses (link_poses()).
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const std::vector<Pose>& poses,
                                                    const std::vector<int>& chain, const Vec3& point) const;
};

/// A link's shape posed in the world (its mesh, or its capsules tessellated).
geometry::TriangleMesh posed_link_mesh(const Link& link, const Pose& pose);

/// The world-frame collision spheres of every link of a posed tree (to plan a second hand around the first).
std::vector<Sphere> posed_spheres(const KinematicTree& tree, const std::vector<Pose>& link_poses);

}  // namespace graspkit::grasp
