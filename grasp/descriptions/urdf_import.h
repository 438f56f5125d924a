// Hands and robots from URDF (SPEC §14), read by urdfdom. Nothing but the URDF is required: the palm is the
// root link (of the subtree `FILE.urdf#LINK`); a finger is a chain from the palm to a leaf, driven by its
// first joint that bends it (mimic joints follow with the URDF's multiplier and offset; a revolute joint
// about the approach axis spreads it and is sampled by postures); it closes in the sense that brings its tip
// towards the other fingers (a parallel jaw's two jaws towards each other); the approach runs from the palm
// towards the fingertips. Links collide by their collision geometry (meshes, boxes, cylinders, spheres),
// covered by spheres at a fixed grid; scenes draw their visual geometry. A sidecar JSON (`FILE.urdf.json`
// beside the file, or one given) may override any of it: "palm", "approach", "fingers", "couplings" (mimic
// relations a URDF lacks), "postures", "standoffs", "sampling", "pads", and for robots "flange", "rest",
// "default_hand", "mounts".
#pragma once

#include "hand_loading.h"
#include "robot_loading.h"

#include <string>

namespace graspkit::grasp {

/// Whether `spec` names a URDF: FILE.urdf or FILE.urdf#LINK.
bool is_urdf(const std::string& spec);

/// The hand of FILE.urdf[#LINK]. Throws graspkit::Error naming the file and the problem (not XML, not a URDF,
/// a joint naming a missing link, a mesh that cannot be read, a subtree link that is not there, no finger).
HandModel load_urdf_hand(const std::string& spec, const HandOptions& options = {});

/// The arm of FILE.urdf[#LINK]: the chain from the root to the flange (the sidecar's, else the last link of
/// the longest chain, counting every joint; ties go to the chain with fewer moving joints), with its
/// collision geometry as capsules, numeric inverse kinematics and the hand of `options.hand` (or the
/// sidecar's default_hand) mounted on the flange.
RobotModel load_urdf_robot(const std::string& spec, const RobotOptions& options);

}  // namespace graspkit::grasp
