// The physics test's scene (SPEC §15) as MJCF, MuJoCo's model format: the object a free body whose collision
// geometry is its convex decomposition and whose mass and inertia are the exact ones of its solid; each hand
// fixed at its palm pose, its links as bodies with the hand's joints, its capsules (a URDF hand's proxy
// spheres) as geoms; finger drives as force-limited position actuators, mimic couplings as joint equalities.
// The same text is what graspkit simulates and what `--mjcf DIR` writes for a user to replay in MuJoCo's
// viewer.
#pragma once

#include "../decomposition/convex_decomposition.h"
#include "../grasp/hands/hand_model.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace graspkit::physics {

struct PhysicsOptions {
  double density = 500;  // kg/m³ of the object
  double mu = 0.5;       // sliding friction, hand and object alike
  double torsion =
      0.005;  // a soft contact's torsional friction γ (m): condim 4 where the hand's contacts are soft
  double timestep = 0.002;         // s
  double squeeze_time = 0.3;       // s of squeeze before the loads
  double load_time = 1.0;          // s of each load
  double release_time = 0.5;       // s of a hand-over's giver opening, the object pulled along −z
  double squeeze_angle = 0.1;      // rad past the planned value, revolute drives
  double squeeze_slide = 0.005;    // m past the planned value, prismatic drives
  double max_displacement = 0.02;  // m: a trial holds when the object's centre stays this close
  double max_rotation = 15;        // degrees: and its orientation this close
  double default_force = 20;       // N: a prismatic drive whose description states no effort
  double default_torque = 1;       // N·m: a revolute one
};

/// The free body: convex parts in the world frame, its mass and inertia.
struct ObjectBody {
  std::vector<geometry::TriangleMesh> parts;          // convex, world frame
  double mass = 0;                                    // kg
  geometry::Vec3 center = geometry::Vec3::Zero();     // centre of mass, world
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m², about the centre, world axes
  double concavity = 0;                               // of the decomposition (m)
};

/// The object of `solid` at `density`, its collision geometry `parts`. Throws graspkit::Error when the solid
/// has no positive volume or the decomposition no part.
ObjectBody object_body(const geometry::TriangleMesh& solid, const decomposition::ConvexDecomposition& parts,
                       double density);

/// A hand as placed in the scene: where its palm is, its joints as planned, the posture whose couplings hold.
struct PlacedHand {
  const grasp::HandModel* hand = nullptr;
  grasp::Pose palm = grasp::Pose::Identity();
  std::vector<double> joints;  // every joint, as HandModel::joints
  std::string posture;         // a posture name (the first when empty or unknown)
  bool soft = false;           // its contacts soft (torsional friction)
  std::string prefix;          // of its bodies', joints' and actuators' names (two hands in one scene)
};

struct Scene {
  std::string xml;  // MJCF, keyframe `grasp` (and `release` when asked)
  std::vector<double> grasp_ctrl, release_ctrl;
};

/// The scene of `hands` holding `object`. With `release`, keyframe `release` sets hands[0]'s drives to its
/// open posture (a hand-over's giver).
Scene physics_scene(const ObjectBody& object, const std::vector<PlacedHand>& hands,
                    const PhysicsOptions& options, bool release = false);

}  // namespace graspkit::physics
