// A parallel-jaw test hand and a pinched box, for the physics suites: pads of nine spheres on two prismatic
// jaws (the second follows the first), closing along x onto a 6 cm cube at the origin.
#pragma once

#include <graspkit/decomposition/convex_decomposition.h>
#include <graspkit/grasp/hands/hand_model.h>
#include <graspkit/grasp/planning/grasp_evaluator.h>
#include <graspkit/physics/physics_scene.h>

#include "support/mesh_generators.h"

namespace graspkit::testing {

constexpr double kCube = 0.06, kPadRadius = 0.004;

inline TriangleMesh centred_cube() {
  return translated(box(kCube, kCube, kCube), Vec3::Constant(-kCube / 2));
}

/// Jaws on +x (and, with `both`, on −x), each `effort` newtons.
inline grasp::HandModel pad_hand(double effort, bool both = true) {
  grasp::HandModel hand;
  hand.name = "pads";
  hand.links.resize(both ? 3 : 2);
  hand.links[0].name = "palm";
  for (int side = 1; side < int(hand.links.size()); ++side) {
    grasp::Link& jaw = hand.links[side];
    jaw.name = side == 1 ? "jaw_a" : "jaw_b";
    for (double y : {-0.02, 0.0, 0.02})
      for (double z : {-0.02, 0.0, 0.02}) jaw.capsules.push_back({Vec3(0, y, z), Vec3(0, y, z), kPadRadius});
    grasp::Joint slide;
    slide.name = jaw.name + "_slide";
    slide.parent = 0;
    slide.child = side;
    slide.type = grasp::JointType::prismatic;
    slide.axis = Vec3(side == 1 ? 1.0 : -1.0, 0, 0);
    slide.lower = 0, slide.upper = 0.08;
    slide.effort = effort;
    if (side == 2) slide.mimic = 0;
    hand.joints.push_back(slide);
  }
  grasp::Finger finger;
  finger.name = "a";
  finger.joint = 0;
  finger.open = 0.06, finger.closed = 0;
  hand.fingers.push_back(finger);
  if (both) {
    finger.name = "b";
    finger.joint = 1;
    hand.fingers.push_back(finger);
  }
  hand.postures.push_back({});
  hand.postures[0].name = "open";
  for (grasp::Link& l : hand.links) grasp::cover_with_spheres(l);
  return hand;
}

/// The jaws touching the cube's faces x = ±3 cm.
inline grasp::PlannedGrasp pinch(const grasp::HandModel& hand) {
  grasp::PlannedGrasp g;
  g.joints.assign(hand.joints.size(), kCube / 2 + kPadRadius);
  g.posture = "open";
  return g;
}

/// The cube as the physics test's free body (its decomposition: itself), density 500.
inline physics::ObjectBody cube_body() {
  const TriangleMesh cube = centred_cube();
  decomposition::ConvexDecomposition parts;
  parts.parts.push_back({cube, 0, {}});
  return physics::object_body(cube, parts, 500);
}

}  // namespace graspkit::testing
