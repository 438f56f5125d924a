// The physics test's scene (SPEC §15): MuJoCo compiles it; the object's mass and inertia are the exact ones;
// the keyframes put the hand where the plan did and the drives past it by the squeeze; the release opens the
// giver.
#include <graspkit/common/error.h>
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/physics/physics_scene.h>

#include "physics_test_hands.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>

namespace graspkit::testing {
namespace {

using physics::PlacedHand;

struct Compiled {
  mjModel* model = nullptr;
  explicit Compiled(const std::string& xml) {
    const std::string path = ::testing::TempDir() + "graspkit_scene_test.xml";
    std::ofstream(path) << xml;
    char error[1024] = "";
    model = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    EXPECT_NE(model, nullptr) << error;
  }
  ~Compiled() {
    if (model) mj_deleteModel(model);
  }
};

TEST(PhysicsScene, TheObjectsMassAndInertiaAreTheExactOnes) {
  // A 2 x 3 x 5 cm box turned by a rotation, density 700: MuJoCo's principal moments are the tensor's
  // eigenvalues.
  Eigen::Matrix3d turn = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  TriangleMesh solid = box(0.02, 0.03, 0.05);
  for (Vec3& v : solid.vertices) v = turn * v + Vec3(0.1, -0.2, 0.3);
  decomposition::ConvexDecomposition parts;
  parts.parts.push_back({solid, 0, {}});
  const physics::ObjectBody body = physics::object_body(solid, parts, 700);
  EXPECT_NEAR(body.mass, 700 * 3e-5, 1e-15);
  const grasp::HandModel hand = pad_hand(5);
  const Compiled scene(
      physics::physics_scene(
          body, {PlacedHand{&hand, grasp::Pose::Identity(), pinch(hand).joints, "", false, ""}}, {})
          .xml);
  ASSERT_NE(scene.model, nullptr);
  const int object = mj_name2id(scene.model, mjOBJ_BODY, "object");
  ASSERT_GE(object, 0);
  EXPECT_NEAR(scene.model->body_mass[object], body.mass, 1e-12 * body.mass);
  Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(body.inertia).eigenvalues();
  std::vector<double> theirs(scene.model->body_inertia + 3 * object,
                             scene.model->body_inertia + 3 * object + 3);
  std::sort(theirs.begin(), theirs.end());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(theirs[k], moments[k], 1e-9 * moments.maxCoeff());
  // The body's frame is the centre of mass (what a trial's displacement measures).
  const Vec3 centre = geometry::mass_properties(solid).center_of_mass;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(scene.model->body_pos[3 * object + k], centre[k], 1e-12);
}

TEST(PhysicsScene, HandLinksNamedLikeTheScenesOwnBodiesAreRenamed) {
  // A URDF hand whose root link is `world` (kept, fixed, above an inferred palm) or a link called `object`.
  grasp::HandModel hand = pad_hand(5);
  hand.links[0].name = "world";
  hand.links.back().name = "object";
  decomposition::ConvexDecomposition parts;
  const TriangleMesh solid = box(0.02, 0.03, 0.05);
  parts.parts.push_back({solid, 0, {}});
  const Compiled scene(
      physics::physics_scene(physics::object_body(solid, parts, 700),
                             {PlacedHand{&hand, grasp::Pose::Identity(), pinch(hand).joints, "", false, ""}},
                             {})
          .xml);
  ASSERT_NE(scene.model, nullptr);
  EXPECT_GE(mj_name2id(scene.model, mjOBJ_BODY, "world_hand"), 0);
  EXPECT_GE(mj_name2id(scene.model, mjOBJ_BODY, "object_hand"), 0);
  EXPECT_NEAR(scene.model->body_mass[mj_name2id(scene.model, mjOBJ_BODY, "object")], 700 * 3e-5, 1e-15);
}

TEST(PhysicsScene, KeyframesHoldThePlanAndTheSqueeze) {
  const grasp::HandModel hand = pad_hand(5);
  grasp::Pose palm = grasp::Pose::Identity();
  palm.translation() = Vec3(0.5, 0, 0.2);
  const physics::Scene scene = physics::physics_scene(
      cube_body(), {PlacedHand{&hand, palm, pinch(hand).joints, "", false, "giver_"}}, {}, true);
  const Compiled compiled(scene.xml);
  ASSERT_NE(compiled.model, nullptr);
  const mjModel* m = compiled.model;
  EXPECT_EQ(m->nu, 1);  // one drive; the second jaw follows it by an equality
  EXPECT_EQ(m->neq, 1);
  EXPECT_EQ(m->nkey, 2);
  const int grasp_key = mj_name2id(m, mjOBJ_KEY, "grasp"), release_key = mj_name2id(m, mjOBJ_KEY, "release");
  ASSERT_GE(grasp_key, 0);
  ASSERT_GE(release_key, 0);
  // The free joint first (the cube's centre, no turn), then the jaws as planned.
  EXPECT_EQ(m->nq, 9);
  EXPECT_NEAR(m->key_qpos[grasp_key * m->nq + 7], kCube / 2 + kPadRadius, 1e-15);
  EXPECT_NEAR(m->key_ctrl[grasp_key * m->nu], kCube / 2 + kPadRadius - 0.005, 1e-15);  // closing: towards 0
  EXPECT_NEAR(m->key_ctrl[release_key * m->nu], 0.06, 1e-15);                          // open
  EXPECT_NEAR(m->actuator_forcerange[1], 5, 1e-15);
  EXPECT_GE(mj_name2id(m, mjOBJ_BODY, "giver_jaw_a"), 0);
  const int palm_body = mj_name2id(m, mjOBJ_BODY, "giver_palm");
  EXPECT_NEAR(m->body_pos[3 * palm_body], 0.5, 1e-15);
  EXPECT_EQ(scene.xml.find("friction=\"0.5 "), scene.xml.find("friction="));  // μ as the plan's
}

TEST(PhysicsScene, RefusesAnObjectWithoutVolumeOrParts) {
  decomposition::ConvexDecomposition none;
  EXPECT_THROW(physics::object_body(centred_cube(), none, 500), Error);
  decomposition::ConvexDecomposition one;
  one.parts.push_back({centred_cube(), 0, {}});
  EXPECT_THROW(physics::object_body(inverted(centred_cube()), one, 500), Error);
  EXPECT_THROW(physics::object_body(centred_cube(), one, -1), Error);
}

}  // namespace
}  // namespace graspkit::testing

namespace graspkit::testing {
namespace {

TEST(PhysicsScene, EachShippedHandSqueezesTowardsItsFingersClosing) {
  // gripper3's slides are half its opening: it squeezes by shrinking them; the Barrett's drives turn towards
  // their closed limits.
  for (const std::string name : {"gripper3", "barrett"}) {
    const grasp::HandModel hand = grasp::load_hand(name);
    std::vector<double> joints = hand.open_configuration(hand.postures.front());
    for (const grasp::Finger& f : hand.fingers)
      joints[f.joint] = 0.5 * (hand.joints[f.joint].lower + hand.joints[f.joint].upper);
    hand.apply_mimics(hand.postures.front(), joints);
    const physics::Scene scene = physics::physics_scene(
        cube_body(), {PlacedHand{&hand, grasp::Pose::Identity(), joints, "", false, ""}}, {});
    ASSERT_FALSE(scene.grasp_ctrl.empty()) << name;
    const grasp::Finger& first = hand.fingers.front();
    const double squeezed = scene.grasp_ctrl.front() - joints[first.joint];
    if (name == "gripper3")
      EXPECT_NEAR(squeezed, -0.005, 1e-15);
    else
      EXPECT_NEAR(squeezed, 0.1, 1e-15);
    EXPECT_NO_THROW(Compiled{scene.xml}) << name;
  }
}

}  // namespace
}  // namespace graspkit::testing
