// Hands as data (SPEC §5): a kinematic tree rooted at the palm, fingers with their driving joints, the
// postures the planner tries (Barrett spreads, the human hand's τ) and its sampling, and the frame it is
// mounted by. Loaded from a JSON description; three ship with graspkit.
#pragma once

#include "../kinematics/kinematic_tree.h"

#include <string>
#include <vector>

namespace graspkit::grasp {

/// A finger closes by its driving joint from `open` towards `closed`; its mimic joints follow.
struct Finger {
  std::string name;
  int joint = -1;      // driving joint
  int tip_joint = -1;  // the joint that moves the last link (breakaway drives it alone)
  std::vector<int>
      links;  // links the driving joint moves (and those of the joints that follow it), base first
  std::vector<std::vector<int>> branches;  // `links` by the joint that moves them out of the palm: a jaw each
  double open = 0, closed = 0;
  double tip_closed = 0;   // where a breakaway tip joint closes to
  bool active = true;      // contributes contacts (the human ring and little fingers do not)
  bool breakaway = false;  // once an inner link is stopped the tip link keeps closing (Barrett)
  /// Two jaws on one drive: a parallel gripper, which centres itself on the object and lies flat against it.
  bool parallel_jaws() const { return branches.size() == 2; }
};

/// Fixed joint values and coupling ratios of one try (a Barrett spread, a human τ), and where it approaches
/// from: a pre-shaped pinch comes fingertips first, so its approach frame sits between the fingertips.
struct Posture {
  std::string name;
  std::vector<std::pair<int, double>> values;  // joint index, value (a finger's drive: where it starts)
  MimicRatios multipliers;                     // joint index, mimic multiplier
  Pose approach = Pose::Identity();            // in the palm frame; the hand's unless the posture has its own
  /// No point of an active finger comes farther than this from the approach frame's origin, however it closes
  /// (made by the loader): an object farther away cannot be touched.
  double reach = 0;
};

enum class ContactModel {
  closing_fingers,  // articulated fingers closed until contact (paper §III.B, Barrett and human hand)
  gripper3,         // rays and a circle place the fingertips (paper §III.A, SPEC §5)
};

struct Gripper3Geometry {
  double separation = 0.04;  // between the two fingertips of one finger
  double tip_radius = 0.0042;
  double min_opening = 0.01005, max_opening = 0.075007;  // between opposing fingertip surfaces
  double finger_length = 0.05;                           // from the palm face to the fingertip centres
  double pregrasp_margin =
      0.01;  // how much wider than the object the fingertips open (each side) before closing
};

/// A hand: its kinematic tree (links[0] is the palm, the root) and what makes it grasp.
struct HandModel : KinematicTree {
  std::string name;
  ContactModel contact_model = ContactModel::closing_fingers;
  std::vector<Finger> fingers;
  std::vector<Posture> postures;  // at least one
  /// The approach frame in the palm frame: origin at the middle of the palm face, z out of the palm.
  Pose approach = Pose::Identity();
  /// The frame that bolts onto an arm's flange, in the palm frame (z away from the arm): mounted, the palm is
  /// at flange · mount⁻¹.
  Pose mount = Pose::Identity();
  double length = 0;  // wrist to fingertip where the description states it (the human hand's), else 0
  std::vector<double> standoffs;  // palm face to object along the approach (closing_fingers)
  int rotations = 8;              // grasp frames about each approach axis (the planner's default)
  std::vector<double> displacements{-0.25, 0.25};  // frame offsets along the axes, fractions of the extent
  std::size_t patience = 40;  // the planner's default stop (PlannerOptions::patience); 0: every candidate
  Gripper3Geometry gripper3;
  /// A link face that comes to lie against the object along an area (a parallel jaw's pad) contributes
  /// contacts spanning it, soft ones (SPEC §14); otherwise a link touches at one point.
  bool pads = false;
  /// Whether a grasp needs every active finger on the object. When not (a URDF hand's default), a finger that
  /// closes to its limit or onto an obstacle stays there, and the others' contacts decide.
  bool fingers_must_touch = true;
  std::string source;   // the file it was read from
  std::string sidecar;  // the file that overrode what a URDF implies; empty: none
  /// What loading it let pass with a repair of its own (a URDF visual mesh that is missing: its collision
  /// geometry drawn instead), one sentence each naming the file.
  std::vector<std::string> warnings;

  /// Joint values of a posture with every finger open.
  std::vector<double> open_configuration(const Posture& posture) const;
  /// The posture of that name (a planned grasp's), or the first when none has it.
  const Posture& posture(const std::string& wanted) const;
  /// Recomputes the mimic joints from the joints they follow, with the posture's ratios.
  void apply_mimics(const Posture& posture, std::vector<double>& values) const;
  using KinematicTree::apply_mimics;
};

}  // namespace graspkit::grasp
