// Hands and robots from URDF, and soft contacts (SPEC §14): a fixture gripper read as its URDF, parallel jaws
// holding a box in force closure only with their pads' soft contacts, mimic limits a coupling cannot reach,
// sidecars, bad files, and the shipped DH arms against their URDFs at random joint values.
#include <graspkit/common/error.h>
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/grasp/descriptions/robot_loading.h>
#include <graspkit/grasp/descriptions/urdf_import.h>
#include <graspkit/grasp/planning/grasp_planner.h>
#include <graspkit/grasp/robots/inverse_kinematics.h>

#include "support/mesh_generators.h"
#include "support/qhull_reference.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

namespace graspkit {
namespace {

using geometry::Vec3;
using grasp::Pose;

const std::string kGripper = testing::data_path("urdf/jaw_gripper.urdf");

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(SoftContacts, TwoAntipodalSoftFingersHoldWhatTwoHardOnesCannot) {
  // Two hard point contacts leave the rotation about the line through them free; torsional friction holds it.
  std::vector<grasp::Contact> contacts{{Vec3(0.05, 0, 0), Vec3(1, 0, 0)},
                                       {Vec3(-0.05, 0, 0), Vec3(-1, 0, 0)}};
  grasp::WrenchSpaceOptions options;
  options.torque_scale = 0.05;
  EXPECT_FALSE(grasp::grasp_quality(contacts, options).force_closure);
  for (grasp::Contact& c : contacts) c.torsion = grasp::kDefaultTorsion;
  const grasp::GraspQuality soft = grasp::grasp_quality(contacts, options);
  ASSERT_TRUE(soft.force_closure);
  const testing::QhullAnswer reference = testing::qhull_epsilon(grasp::contact_wrenches(contacts, options));
  ASSERT_EQ(reference.status, "ok");
  EXPECT_NEAR(soft.epsilon, reference.epsilon, 1e-9);
  // The two torsion wrenches follow each soft contact's cone edges: [n, ((p - c) x n +- g n) / rho].
  const auto w = grasp::contact_wrenches(contacts, options);
  ASSERT_EQ(w.size(), 2u * (8 + 2));
  EXPECT_NEAR(w[8].tail<3>().x(), -grasp::kDefaultTorsion / 0.05, 1e-15);
  EXPECT_NEAR(w[9].tail<3>().x(), grasp::kDefaultTorsion / 0.05, 1e-15);
  contacts[0].torsion = -1;
  EXPECT_THROW(grasp::contact_wrenches(contacts, options), Error);
}

TEST(SoftContacts, RandomSoftGraspsAgreeWithQhull) {
  std::mt19937_64 random(7);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> torsion(0.001, 0.02);
  int force_closure = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<grasp::Contact> contacts;
    for (int k = 0; k < 3; ++k) {
      const Vec3 n = Vec3(gauss(random), gauss(random), gauss(random)).normalized();
      contacts.push_back({0.05 * n, n, k == 0 ? 0.0 : torsion(random)});
    }
    grasp::WrenchSpaceOptions options;
    options.torque_scale = 0.05;
    const grasp::GraspQuality q = grasp::grasp_quality(contacts, options);
    const testing::QhullAnswer reference = testing::qhull_epsilon(grasp::contact_wrenches(contacts, options));
    EXPECT_EQ(q.force_closure, reference.status == "ok");
    if (q.force_closure) {
      EXPECT_NEAR(q.epsilon, reference.epsilon, 1e-9 * (1 + reference.epsilon));
      ++force_closure;
    }
  }
  EXPECT_GT(force_closure, 3);
}

TEST(Urdf, TheFixtureGripperIsReadAsItsUrdf) {
  const grasp::HandModel hand = grasp::load_hand(kGripper);
  EXPECT_EQ(hand.name, "jaw_gripper");
  EXPECT_EQ(hand.links.front().name, "palm");
  ASSERT_EQ(hand.links.size(), 4u);
  const grasp::Joint& right = hand.joints[hand.joint_index("right_slide")];
  EXPECT_EQ(right.type, grasp::JointType::prismatic);
  EXPECT_EQ(right.mimic, hand.joint_index("left_slide"));
  EXPECT_EQ(right.multiplier, 1);  // URDF's defaults
  EXPECT_EQ(right.offset, 0);
  EXPECT_EQ(right.upper, 0.05);
  EXPECT_TRUE(right.axis.isApprox(Vec3(0, -1, 0)));
  // One finger, both jaws, closing towards each other from the open 0.05 m.
  ASSERT_EQ(hand.fingers.size(), 1u);
  const grasp::Finger& f = hand.fingers.front();
  EXPECT_EQ(hand.joints[f.joint].name, "left_slide");
  EXPECT_EQ(f.open, 0.05);
  EXPECT_EQ(f.closed, 0.0);
  EXPECT_EQ(f.branches.size(), 2u);
  // The approach leaves the palm along +z from its face (0.04 m up, plus the proxies' margin).
  EXPECT_GT(hand.approach.linear().col(2).dot(Vec3::UnitZ()),
            0.9999);  // the proxies' grid: not exactly symmetric
  EXPECT_NEAR(hand.approach.translation().z(), 0.04, 0.005);
  EXPECT_TRUE(hand.pads);
  // Proxies cover the geometry: random points of each link's faces within a sphere (the right jaw's
  // cylinder's sides are slivers, 6 cm long and 1.3 mm wide).
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> unit(0, 1);
  for (const grasp::Link& link : hand.links)
    for (const auto& t : link.mesh.triangles) {
      if (link.spheres.empty()) break;
      const Vec3 &a = link.mesh.vertices[t[0]], &b = link.mesh.vertices[t[1]], &c = link.mesh.vertices[t[2]];
      for (int k = 0; k < 20; ++k) {
        double u = unit(random), v = unit(random);
        if (u + v > 1) u = 1 - u, v = 1 - v;
        const Vec3 p = a + u * (b - a) + v * (c - a);
        bool covered = false;
        for (const grasp::Sphere& s : link.spheres) covered = covered || (s.center - p).norm() <= s.radius;
        EXPECT_TRUE(covered) << link.name << ": " << p.transpose();
      }
    }
  // The visual geometry is what scenes draw: the right jaw's cylinder, the left jaw's collision box (no
  // visual).
  EXPECT_FALSE(hand.links[hand.link_index("right_jaw")].mesh.empty());
  EXPECT_EQ(hand.links[hand.link_index("left_jaw")].mesh.triangles.size(), 12u);
  EXPECT_TRUE(hand.links[hand.link_index("tcp")].mesh.empty());
}

struct JawPlan {
  grasp::PlanResult result;
  grasp::WrenchSpaceOptions wrench;
};

JawPlan plan_box(const grasp::HandModel& hand, const geometry::SurfaceQueries& object,
                 grasp::PlannerOptions options) {
  options.wrench =
      grasp::default_wrench_options(object.mesh(), geometry::mass_properties(object.mesh()).center_of_mass);
  options.count = 4;
  options.threads = 1;
  return {grasp::plan_grasps(hand, grasp::GraspTarget::of(object), {}, options), options.wrench};
}

TEST(Urdf, ParallelJawsHoldABoxOnlyWithTheirPads) {
  const grasp::HandModel hand = grasp::load_hand(kGripper);
  const geometry::SurfaceQueries box(
      testing::translated(testing::box(0.04, 0.05, 0.12), Vec3(-0.02, -0.025, 0)));
  const JawPlan pads = plan_box(hand, box, {});
  ASSERT_FALSE(pads.result.grasps.empty());
  for (const grasp::PlannedGrasp& g : pads.result.grasps) {
    ASSERT_TRUE(g.quality.force_closure);
    // The mimic jaw at exactly the driving one's value; both jaws touch, each along its pad.
    EXPECT_EQ(g.joints[hand.joint_index("right_slide")], g.joints[hand.joint_index("left_slide")]);
    std::set<std::string> links;
    std::vector<grasp::Contact> contacts;
    for (const grasp::FingerContact& c : g.contacts) {
      links.insert(hand.links[c.link].name);
      EXPECT_TRUE(c.pad);
      EXPECT_EQ(c.contact.torsion, grasp::kDefaultTorsion);
      EXPECT_LE(box.closest(c.contact.position).distance, 1e-12);
      contacts.push_back(c.contact);
    }
    EXPECT_EQ(links, (std::set<std::string>{"left_jaw", "right_jaw"}));
    EXPECT_GT(g.contacts.size(), 2u);
    const testing::QhullAnswer reference =
        testing::qhull_epsilon(grasp::contact_wrenches(contacts, pads.wrench));
    EXPECT_NEAR(g.quality.epsilon, reference.epsilon, 1e-9);
  }
  // Hard contacts of the same pads still hold (several points per pad); one point per jaw never does.
  grasp::PlannerOptions hard;
  hard.soft_contacts = grasp::PlannerOptions::SoftContacts::none;
  EXPECT_FALSE(plan_box(hand, box, hard).result.grasps.empty());
  grasp::HandModel points = hand;
  points.pads = false;
  EXPECT_TRUE(plan_box(points, box, hard).result.grasps.empty());
  // A soft point per jaw does.
  grasp::PlannerOptions soft;
  soft.soft_contacts = grasp::PlannerOptions::SoftContacts::all;
  EXPECT_FALSE(plan_box(points, box, soft).result.grasps.empty());
}

TEST(Urdf, AMissingVisualMeshIsDrawnAsTheCollisionGeometry) {
  // The fixture gripper with its palm's visual box replaced by a mesh file that is not there.
  std::ifstream in(kGripper);
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  const std::string box =
      R"(<visual><origin xyz="0 0 0.02"/><geometry><box size="0.04 0.12 0.04"/></geometry></visual>)";
  ASSERT_NE(urdf.find(box), std::string::npos);
  urdf.replace(urdf.find(box), box.size(),
               R"(<visual><geometry><mesh filename="meshes/palm_visual.dae"/></geometry></visual>)");
  const std::string path = write(testing::temp_dir("urdf-missing-visual"), "gripper.urdf", urdf);
  const grasp::HandModel hand = grasp::load_hand(path);
  const grasp::HandModel original = grasp::load_hand(kGripper);
  ASSERT_EQ(hand.warnings.size(), 1u);
  EXPECT_NE(hand.warnings[0].find("palm_visual.dae"), std::string::npos) << hand.warnings[0];
  EXPECT_EQ(hand.warnings[0].rfind(path, 0), 0u) << "names the file: " << hand.warnings[0];
  EXPECT_TRUE(original.warnings.empty());
  // Drawn as its collision box, which is where the visual box was: the same mesh, the same proxies.
  EXPECT_EQ(hand.links[0].mesh.vertices, original.links[0].mesh.vertices);
  EXPECT_EQ(hand.links[0].spheres.size(), original.links[0].spheres.size());
  // A collision mesh that is missing still refuses the hand.
  std::string no_collision = text.str();
  const std::string collision =
      R"(<collision><origin xyz="0 0 0.02"/><geometry><box size="0.04 0.12 0.04"/></geometry></collision>)";
  no_collision.replace(no_collision.find(collision), collision.size(),
                       R"(<collision><geometry><mesh filename="meshes/palm.stl"/></geometry></collision>)");
  EXPECT_THROW(
      grasp::load_hand(write(testing::temp_dir("urdf-missing-collision"), "gripper.urdf", no_collision)),
      Error);
}

// The fixture gripper with its mimic jaw's limits copied from the other jaw with the sign flipped, as public
// URDFs of linkage grippers have them (a Robotiq 2F-85's: its mimics of multiplier -1 keep [0, 0.8757]): the
// coupling carries the jaw over [0, 0.05], which meets [-0.05, 0] in a point only, so the drive could not
// move. The jaw takes [0, 0.05], with a warning naming the file and the joint, and the gripper holds the box
// again.
TEST(Urdf, AMimicJointsLimitsItsCouplingCannotReachAreItsCouplings) {
  std::ifstream in(kGripper);
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  const std::string limits = R"(<limit lower="0" upper="0.05" effort="20" velocity="0.1"/>
    <mimic joint="left_slide"/>)";
  ASSERT_NE(urdf.find(limits), std::string::npos);
  std::string flipped = limits;
  flipped.replace(flipped.find(R"(lower="0" upper="0.05")"), 22, R"(lower="-0.05" upper="0")");
  urdf.replace(urdf.find(limits), limits.size(), flipped);
  const std::string path = write(testing::temp_dir("urdf-mimic-limits"), "gripper.urdf", urdf);
  const grasp::HandModel hand = grasp::load_hand(path);
  const grasp::Joint& jaw = hand.joints[hand.joint_index("right_slide")];
  EXPECT_EQ(jaw.lower, 0.0);
  EXPECT_EQ(jaw.upper, 0.05);
  ASSERT_EQ(hand.warnings.size(), 1u);
  EXPECT_EQ(hand.warnings[0].rfind(path, 0), 0u) << hand.warnings[0];
  EXPECT_NE(hand.warnings[0].find("right_slide"), std::string::npos) << hand.warnings[0];
  const geometry::SurfaceQueries box(
      testing::translated(testing::box(0.04, 0.05, 0.12), Vec3(-0.02, -0.025, 0)));
  EXPECT_FALSE(plan_box(hand, box, {}).result.grasps.empty());
  // Limits that cut into the coupling's range are the joint's stops, kept without a word.
  std::string stopped = text.str();
  std::string narrower = limits;
  narrower.replace(narrower.find(R"(upper="0.05")"), 12, R"(upper="0.03")");
  stopped.replace(stopped.find(limits), limits.size(), narrower);
  const grasp::HandModel stopping =
      grasp::load_hand(write(testing::temp_dir("urdf-mimic-stop"), "gripper.urdf", stopped));
  EXPECT_EQ(stopping.joints[stopping.joint_index("right_slide")].upper, 0.03);
  EXPECT_TRUE(stopping.warnings.empty());
}

// Pieces of the hand URDFs the tests write: a link's collision box of `size` centred at `xyz`; a revolute
// joint with `limits` as the URDF writes them (lower, upper, effort), its origin at `xyz` (turned by `rpy`),
// then any further tags (a mimic).
std::string collision_box(const std::string& size, const std::string& xyz) {
  return "<collision><origin xyz=\"" + xyz + "\"/><geometry><box size=\"" + size +
         "\"/></geometry></collision>";
}
std::string revolute_joint(const std::string& limits, const std::string& name, const std::string& parent,
                           const std::string& child, const std::string& xyz, const std::string& axis,
                           const std::string& extra = "", const std::string& rpy = "") {
  return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" +
         child + "\"/><origin xyz=\"" + xyz + "\"" + (rpy.empty() ? "" : " rpy=\"" + rpy + "\"") +
         "/><axis xyz=\"" + axis + "\"/><limit " + limits + " velocity=\"1\"/>" + extra + "</joint>";
}
std::string mimic_of(const std::string& joint, const std::string& multiplier) {
  return "<mimic joint=\"" + joint + "\" multiplier=\"" + multiplier + "\"/>";
}

// A humanlike hand as a new user's URDF has it: the fingers hang below a forearm and a two-joint wrist, each
// finger has a sideways joint before its knuckles, and one finger's spread, about a tilted axis, is mimicked
// by its neighbour's.
std::string forearm_hand_urdf() {
  const std::string range = R"(lower="-0.3" upper="1.5" effort="1")";
  std::string u = "<robot name=\"forearm_hand\"><link name=\"world\"/>";
  u += "<link name=\"forearm\">" + collision_box("0.06 0.06 0.2", "0 0 -0.1") +
       "</link><link name=\"wrist\"/>";
  u += "<link name=\"palm\">" + collision_box("0.08 0.02 0.09", "0 0 0.045") + "</link>";
  u += R"(<joint name="mount" type="fixed"><parent link="world"/><child link="forearm"/></joint>)";
  u += "<joint name=\"WRJ1\" type=\"revolute\"><parent link=\"forearm\"/><child link=\"wrist\"/>"
       "<origin xyz=\"0 0 0.01\" rpy=\"0 0 0.3\"/><axis xyz=\"0 1 0\"/>"
       "<limit lower=\"-0.5\" upper=\"0.5\" effort=\"1\" velocity=\"1\"/></joint>";
  u += revolute_joint(range, "WRJ2", "wrist", "palm", "0 0 0.02", "1 0 0");
  const char* xs[] = {"-0.025", "0", "0.025"};
  for (int i = 0; i < 3; ++i) {
    const std::string f = "f" + std::to_string(i), base = f + "_base", proximal = f + "_proximal";
    u += "<link name=\"" + base + "\"/><link name=\"" + proximal + "\">" +
         collision_box("0.015 0.015 0.04", "0 0 0.02") + "</link><link name=\"" + f + "_distal\">" +
         collision_box("0.015 0.015 0.03", "0 0 0.015") + "</link>";
    // Finger 0's spread about a tilted axis, finger 1's mimicking it; finger 2 turns sideways on its own.
    const std::string sideways = i == 0 ? "spread" : i == 1 ? "f1_spread" : "f2_abduction";
    u += revolute_joint(range, sideways, "palm", base, std::string(xs[i]) + " 0 0.09",
                        i == 2 ? "0 1 0" : "0 0.8 0.6", i == 1 ? mimic_of("spread", "-0.5") : "");
    u += revolute_joint(range, f + "_j3", base, proximal, "0 0 0", "1 0 0");
    u += revolute_joint(range, f + "_j2", proximal, f + "_distal", "0 0 0.04", "1 0 0");
  }
  u += "<link name=\"thumb\">" + collision_box("0.015 0.015 0.05", "0 0 0.025") + "</link>";
  u += revolute_joint(range, "thumb_j1", "palm", "thumb", "0 -0.03 0.03", "1 0 0");
  return u + "</robot>";
}

TEST(Urdf, APalmBelowAWristIsWhereTheFingersBranch) {
  const std::string path = write(testing::temp_dir("urdf-forearm"), "hand.urdf", forearm_hand_urdf());
  const grasp::HandModel hand = grasp::load_hand(path);
  EXPECT_EQ(hand.links[0].name, "palm");
  // The forearm keeps its collision geometry, fixed where it is at zero: the wrist's joints do not move.
  const int forearm = [&] {
    for (std::size_t l = 0; l < hand.links.size(); ++l)
      if (hand.links[l].name == "forearm") return int(l);
    return -1;
  }();
  ASSERT_GE(forearm, 0);
  EXPECT_FALSE(hand.links[forearm].spheres.empty());
  for (const char* wrist : {"WRJ1", "WRJ2"}) {
    const int k = hand.joint_index(wrist);
    ASSERT_GE(k, 0) << wrist;
    EXPECT_EQ(hand.joints[k].type, grasp::JointType::fixed) << wrist;
  }
  std::vector<double> zero(hand.joints.size(), 0.0);
  const std::vector<Pose> poses = hand.link_poses(Pose::Identity(), zero);
  const Pose wrist = Eigen::Translation3d(0, 0, 0.01) * Eigen::AngleAxisd(0.3, Vec3::UnitZ()) *
                     Eigen::Translation3d(0, 0, 0.02);
  EXPECT_LT((poses[forearm].matrix() - wrist.inverse().matrix()).norm(), 1e-12);
  // Fingers are driven by their first knuckle (which the next shares an axis with), not by the joint that
  // turns them sideways; the spread that a neighbour mimics is a posture, not a finger.
  std::set<std::string> drives;
  for (const grasp::Finger& f : hand.fingers) drives.insert(hand.joints[f.joint].name);
  EXPECT_EQ(drives, (std::set<std::string>{"f0_j3", "f1_j3", "f2_j3", "thumb_j1"}));
  ASSERT_GE(hand.postures.size(), 2u);
  const int spread = hand.joint_index("spread");
  bool spread_varies = false;
  for (const grasp::Posture& p : hand.postures)
    for (const auto& [k, value] : p.values) spread_varies = spread_varies || (k == spread && value != 0);
  EXPECT_TRUE(spread_varies);
  // Named, a palm is the hand: what is above it stays out.
  EXPECT_EQ(grasp::load_hand(path + "#palm").links.size(), hand.links.size() - 3);
}

// Two fingers and a thumb that lies in the palm's plane at zero, across its front: its flexion then moves it
// along the palm, never towards the fingers; turned about its own length it faces them.
std::string flat_thumb_hand_urdf() {
  const std::string range = R"(lower="-0.3" upper="1.5" effort="1")";
  std::string u = "<robot name=\"flat_thumb\"><link name=\"palm\">" +
                  collision_box("0.08 0.02 0.09", "0 0 0.045") + "</link>";
  for (const std::string x : {"-0.02", "0.02"}) {
    const std::string f = x[0] == '-' ? "f0" : "f1";
    u += "<link name=\"" + f + "_proximal\">" + collision_box("0.015 0.015 0.04", "0 0 0.02") +
         "</link><link name=\"" + f + "_distal\">" + collision_box("0.015 0.015 0.03", "0 0 0.015") +
         "</link>";
    u += revolute_joint(range, f + "_j3", "palm", f + "_proximal", x + " 0 0.09", "1 0 0");
    u += revolute_joint(range, f + "_j2", f + "_proximal", f + "_distal", "0 0 0.04", "1 0 0");
  }
  // The thumb's frame: z along it, tilted across the palm's front; it flexes about y, the palm's normal.
  u += "<link name=\"thumb_base\"/><link name=\"thumb_proximal\">" +
       collision_box("0.015 0.015 0.06", "0 0 0.03") + "</link><link name=\"thumb_distal\">" +
       collision_box("0.015 0.015 0.04", "0 0 0.02") + "</link>";
  u += revolute_joint(range, "thumb_rotation", "palm", "thumb_base", "0.03 -0.02 0.04", "0 0 -1", "",
                      "0 -0.8 0");
  u += revolute_joint(range, "thumb_j2", "thumb_base", "thumb_proximal", "0 0 0", "0 1 0");
  u += revolute_joint(range, "thumb_j1", "thumb_proximal", "thumb_distal", "0 0 0.06", "0 1 0");
  return u + "</robot>";
}

TEST(Urdf, AThumbInThePalmsPlaneTurnsToFaceTheFingers) {
  const std::string path = write(testing::temp_dir("urdf-flat-thumb"), "hand.urdf", flat_thumb_hand_urdf());
  const grasp::HandModel hand = grasp::load_hand(path);
  std::set<std::string> drives;
  for (const grasp::Finger& f : hand.fingers) drives.insert(hand.joints[f.joint].name);
  EXPECT_EQ(drives, (std::set<std::string>{"f0_j3", "f1_j3", "thumb_j2"}));
  // Every posture turns the thumb, and nothing else: the fingers have no joint before their drives.
  const int rotation = hand.joint_index("thumb_rotation");
  ASSERT_FALSE(hand.postures.empty());
  for (const grasp::Posture& p : hand.postures) {
    ASSERT_EQ(p.values.size(), 1u);
    EXPECT_EQ(p.values.begin()->first, rotation);
    EXPECT_GT(p.values.begin()->second, 0.5);
  }
  // Turned, the thumb closes against the fingers: the best grasp of a whole, coarse sampling (four turns, two
  // displacements; the hand's own took the sanitizer build nearly four minutes) holds a 2 cm rod more firmly
  // (ε) than with the thumb lying flat (every posture at zero) and a 6 cm can at least twice as firmly, 2.4
  // and 5.0 times when this was written.
  grasp::HandModel flat = hand;
  for (grasp::Posture& p : flat.postures) p.values.clear();
  grasp::PlannerOptions exhaustive;  // the best of the whole sampling: no search order to depend on
  exhaustive.patience = 0;
  exhaustive.rotations = 4;
  exhaustive.displacements = {-0.3, 0.3};
  for (const double radius : {0.01, 0.03}) {
    const geometry::SurfaceQueries object(testing::cylinder(radius, 0.1, 32));
    const JawPlan turned = plan_box(hand, object, exhaustive), lying = plan_box(flat, object, exhaustive);
    ASSERT_FALSE(turned.result.grasps.empty()) << radius;
    ASSERT_FALSE(lying.result.grasps.empty()) << radius;
    EXPECT_GT(turned.result.grasps[0].quality.epsilon,
              (radius < 0.02 ? 1.25 : 2.0) * lying.result.grasps[0].quality.epsilon)
        << radius;
  }
}

// A parallel jaw whose fingers ride a four-bar linkage, as a Robotiq 2F's URDF has it: on each side an outer
// knuckle (the drive on the left, a mimic on the right), an inner finger on it that a mimic keeps upright,
// and an inner knuckle beside it, a leaf of its own (URDF has no closed loops). The left side's two
// branches come first in the file.
std::string linkage_jaw_urdf() {
  const std::string range = R"(lower="-0.8" upper="0.8" effort="10")";
  std::string u = "<robot name=\"linkage_jaw\"><link name=\"base\">" +
                  collision_box("0.04 0.08 0.03", "0 0 0.015") + "</link>";
  for (const std::string side : {"left", "right"}) {
    const bool left = side == "left";
    const std::string y = left ? "-0.03" : "0.03", inward = left ? "0.004" : "-0.004";
    const char* axis = left ? "-1 0 0" : "1 0 0";
    u += "<link name=\"" + side + "_outer_knuckle\">" + collision_box("0.01 0.01 0.05", "0 0 0.025") +
         "</link>";
    u += "<link name=\"" + side + "_inner_finger\">" +
         collision_box("0.02 0.006 0.04", "0 " + inward + " 0.02") + "</link>";
    u += "<link name=\"" + side + "_inner_knuckle\">" + collision_box("0.008 0.008 0.05", "0 0 0.025") +
         "</link>";
    u += revolute_joint(range, left ? "finger_joint" : "right_outer_knuckle_joint", "base",
                        side + "_outer_knuckle", "0 " + y + " 0.05", axis,
                        left ? "" : mimic_of("finger_joint", "1"));
    u += revolute_joint(range, side + "_inner_finger_joint", side + "_outer_knuckle", side + "_inner_finger",
                        "0 0 0.05", axis, mimic_of("finger_joint", "-1"));
    u += revolute_joint(range, side + "_inner_knuckle_joint", "base", side + "_inner_knuckle",
                        "0 " + y + " 0.035", axis, mimic_of("finger_joint", "1"));
  }
  return u + "</robot>";
}

TEST(Urdf, ALinkageJawClosesItsInnerFingersOnEachOther) {
  // Its closing sense is the one that brings the two sides together, not the left side's two branches.
  const std::string path = write(testing::temp_dir("urdf-linkage"), "jaw.urdf", linkage_jaw_urdf());
  const grasp::HandModel hand = grasp::load_hand(path);
  ASSERT_EQ(hand.fingers.size(), 1u);
  const grasp::Finger& jaw = hand.fingers[0];
  EXPECT_EQ(hand.joints[jaw.joint].name, "finger_joint");
  EXPECT_EQ(jaw.open, -0.8);
  EXPECT_EQ(jaw.closed, 0.8);
  // Its two jaws are its two sides, each an outer knuckle with its inner finger and an inner knuckle.
  ASSERT_EQ(jaw.branches.size(), 2u);
  for (const std::vector<int>& side : jaw.branches) {
    std::set<std::string> sides;
    for (int l : side) sides.insert(hand.links[l].name.substr(0, hand.links[l].name.find('_')));
    EXPECT_EQ(sides.size(), 1u) << "a jaw of both sides";
    EXPECT_EQ(side.size(), 3u);
  }
  // And it holds a 3 cm box between its inner fingers.
  const geometry::SurfaceQueries box(
      testing::translated(testing::box(0.02, 0.03, 0.06), Vec3(-0.01, -0.015, 0)));
  const JawPlan plan = plan_box(hand, box, {});
  ASSERT_FALSE(plan.result.grasps.empty());
  std::set<std::string> links;
  for (const grasp::FingerContact& c : plan.result.grasps[0].contacts) links.insert(hand.links[c.link].name);
  EXPECT_EQ(links, (std::set<std::string>{"left_inner_finger", "right_inner_finger"}));
}

// Two opposed fingers of three links: the knuckle drives, the middle joint closes by breakaway, and the last
// joint mimics the middle one (as the Schunk SVH's last knuckle does), not the drive.
std::string mimic_tip_hand_urdf() {
  const std::string range = R"(lower="0" upper="1.5" effort="1")";
  std::string u = "<robot name=\"mimic_tip\"><link name=\"palm\">" +
                  collision_box("0.08 0.03 0.02", "0 0 0.01") + "</link>";
  for (const std::string side : {"a", "b"}) {
    const std::string x = side == "a" ? "0.03" : "-0.03", axis = side == "a" ? "0 -1 0" : "0 1 0";
    u += "<link name=\"" + side + "_proximal\">" + collision_box("0.012 0.012 0.04", "0 0 0.02") + "</link>";
    u += "<link name=\"" + side + "_middle\">" + collision_box("0.012 0.012 0.03", "0 0 0.015") + "</link>";
    u += "<link name=\"" + side + "_distal\">" + collision_box("0.012 0.012 0.025", "0 0 0.0125") + "</link>";
    u += revolute_joint(range, side + "_j3", "palm", side + "_proximal", x + " 0 0.02", axis);
    u += revolute_joint(range, side + "_j2", side + "_proximal", side + "_middle", "0 0 0.04", axis);
    u += revolute_joint(range, side + "_j1", side + "_middle", side + "_distal", "0 0 0.03", axis,
                        mimic_of(side + "_j2", "1.2"));
  }
  return u + "</robot>";
}

TEST(Urdf, BreakawayKeepsTheTipsMimic) {
  // A block between the proximal links stops them; the middle joint closes on and the last one follows it by
  // its mimic, j1 = 1.2 j2 (before, breakaway drove j1 alone and left j2 open).
  const std::string path = write(testing::temp_dir("urdf-mimic-tip"), "hand.urdf", mimic_tip_hand_urdf());
  const grasp::HandModel hand = grasp::load_hand(path);
  const geometry::SurfaceQueries block(
      testing::translated(testing::box(0.04, 0.04, 0.02), Vec3(-0.02, -0.02, 0.03)));
  grasp::CollisionWorld world;
  world.object = &block;
  for (std::size_t f = 0; f < hand.fingers.size(); ++f) {
    ASSERT_TRUE(hand.fingers[f].breakaway);
    std::vector<double> values = hand.open_configuration(hand.postures.front());
    const grasp::ClosingResult r =
        grasp::close_finger(hand, hand.postures.front(), int(f), Pose::Identity(), values, world);
    ASSERT_EQ(r.outcome, grasp::FingerOutcome::touched);
    const std::string side = hand.links[hand.fingers[f].links.front()].name.substr(0, 1);
    const double j2 = values[hand.joint_index(side + "_j2")], j1 = values[hand.joint_index(side + "_j1")];
    EXPECT_GT(j2, 0.1) << side << ": the middle joint closed on";
    EXPECT_NEAR(j1, 1.2 * j2, 1e-12) << side;
    EXPECT_GE(r.contacts.size(), 2u) << "the proximal link's and the tip's";
  }
}

TEST(Urdf, SubtreesAndSidecars) {
  const std::string dir = testing::temp_dir("urdf-sidecar");
  std::ifstream in(kGripper);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The jaw alone as a (sub)tree has no moving joint: no finger.
  EXPECT_THROW(grasp::load_hand(kGripper + "#left_jaw"), Error);
  EXPECT_THROW(grasp::load_hand(kGripper + "#no_such_link"), Error);
  // A sidecar turns the mimic into an independent jaw's coupling with another ratio, and renames the finger.
  const std::string urdf = write(dir, "g.urdf", text);
  write(dir, "g.urdf.json", R"({"couplings": {"right_slide": {"joint": "left_slide", "multiplier": 0.5}},
                                "fingers": [{"name": "jaws", "joint": "left_slide", "closing": -1}]})");
  const grasp::HandModel hand = grasp::load_hand(urdf);
  EXPECT_EQ(hand.sidecar, urdf + ".json");
  EXPECT_EQ(hand.fingers.front().name, "jaws");
  EXPECT_EQ(hand.joints[hand.joint_index("right_slide")].multiplier, 0.5);
  write(dir, "bad.json", R"({"couplings": {"right_slide": {"joint": "right_slide"}}})");
  grasp::HandOptions options;
  options.config = dir + "/bad.json";
  try {
    grasp::load_hand(urdf, options);
    FAIL() << "a joint coupled to itself was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
  }
}

TEST(Urdf, BadFilesAreOneErrorNamingTheFile) {
  const std::string dir = testing::temp_dir("urdf-bad");
  const std::string head =
      R"(<?xml version="1.0"?><robot name="r"><link name="a"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>)";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"garbage", "\x01\x02 not xml at all"},
      {"not_robot", "<?xml version=\"1.0\"?><scene/>"},
      {"missing_child",
       head +
           R"(<joint name="j" type="revolute"><parent link="a"/><child link="b"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>)"},
      {"nan_origin",
       head +
           R"(<link name="b"><collision><geometry><sphere radius="0.01"/></geometry></collision></link><joint name="j" type="revolute"><parent link="a"/><child link="b"/><origin xyz="nan 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>)"},
      {"negative_box",
       head +
           R"(<link name="b"><collision><geometry><box size="-0.1 0.1 0.1"/></geometry></collision></link><joint name="j" type="revolute"><parent link="a"/><child link="b"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>)"},
      {"missing_mesh",
       head +
           R"(<link name="b"><visual><geometry><mesh filename="nowhere.stl"/></geometry></visual></link><joint name="j" type="revolute"><parent link="a"/><child link="b"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>)"},
      {"mimic_cycle",
       head +
           R"(<link name="b"><collision><geometry><sphere radius="0.01"/></geometry></collision></link><link name="c"><collision><geometry><sphere radius="0.01"/></geometry></collision></link><joint name="j" type="revolute"><parent link="a"/><child link="b"/><limit lower="0" upper="1" effort="1" velocity="1"/><mimic joint="k"/></joint><joint name="k" type="revolute"><parent link="a"/><child link="c"/><limit lower="0" upper="1" effort="1" velocity="1"/><mimic joint="j"/></joint></robot>)"},
      // Loops in the joint tree: urdfdom leaks these models (found by fuzz_urdf), so graspkit refuses them
      // first.
      {"self_parent",
       head + R"(<joint name="j" type="fixed"><parent link="a"/><child link="a"/></joint></robot>)"},
      {"joint_loop",
       head +
           R"(<link name="b"/><link name="c"/><joint name="j" type="fixed"><parent link="b"/><child link="c"/></joint><joint name="k" type="fixed"><parent link="c"/><child link="b"/></joint></robot>)"},
      // A link of a 100 m box: billions of proxies' samples, refused before any is made.
      {"huge_box",
       head +
           R"(<link name="b"><collision><geometry><box size="100 100 100"/></geometry></collision></link><joint name="j" type="revolute"><parent link="a"/><child link="b"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>)"},
      {"package_unresolved",
       head +
           R"(<link name="b"><visual><geometry><mesh filename="package://p/m.stl"/></geometry></visual></link><joint name="j" type="revolute"><parent link="a"/><child link="b"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>)"},
  };
  for (const auto& [name, text] : cases) {
    const std::string path = write(dir, name + ".urdf", text);
    try {
      grasp::load_hand(path);
      ADD_FAILURE() << name << " was accepted";
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(path, 0), 0u) << name << ": " << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << name << ": " << message;
    }
  }
  grasp::RobotOptions robot;
  robot.hand = "barrett";
  EXPECT_THROW(grasp::load_robot(dir + "/garbage.urdf", robot), Error);
}

// The rigid motion A with F_urdf(q) = A · F_dh(q) · B for constant A, B, fitted from relative motions (whose
// rotation axes A turns and whose translations it conjugates), then B from one configuration.
void expect_same_chain(const grasp::RobotModel& dh, const grasp::RobotModel& urdf, std::uint64_t seed) {
  ASSERT_EQ(dh.variables.size(), urdf.variables.size());
  std::mt19937_64 random(seed);
  const auto sample = [&]() {
    std::vector<double> q;
    for (int k : dh.variables) {
      const grasp::Joint& j = dh.arm.joints[k];
      q.push_back(
          std::uniform_real_distribution<double>(std::max(j.lower, -3.0), std::min(j.upper, 3.0))(random));
    }
    return q;
  };
  const std::vector<double> q0 = sample();
  const Pose d0 = dh.flange_pose(q0), u0 = urdf.flange_pose(q0);
  std::vector<std::pair<Pose, Pose>> motions;  // (urdf, dh) relative motions from q0
  for (int k = 0; k < 12; ++k) {
    const std::vector<double> q = sample();
    motions.push_back({urdf.flange_pose(q) * u0.inverse(), dh.flange_pose(q) * d0.inverse()});
  }
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (const auto& [u, d] : motions) {
    const Eigen::AngleAxisd au(u.linear()), ad(d.linear());
    h += (ad.angle() * ad.axis()) * (au.angle() * au.axis()).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d r = svd.matrixV() * svd.matrixU().transpose();
  if (r.determinant() < 0) {
    Eigen::Matrix3d v = svd.matrixV();
    v.col(2) *= -1;
    r = v * svd.matrixU().transpose();
  }
  Eigen::MatrixXd lhs(3 * motions.size(), 3);
  Eigen::VectorXd rhs(3 * motions.size());
  for (std::size_t k = 0; k < motions.size(); ++k) {
    lhs.block<3, 3>(3 * k, 0) = Eigen::Matrix3d::Identity() - motions[k].first.linear();
    rhs.segment<3>(3 * k) = motions[k].first.translation() - r * motions[k].second.translation();
  }
  Pose a = Pose::Identity();
  a.linear() = r;
  a.translation() = lhs.colPivHouseholderQr().solve(rhs);
  const Pose b = d0.inverse() * a.inverse() * u0;
  for (int k = 0; k < 20; ++k) {
    const std::vector<double> q = sample();
    const Pose expected = a * dh.flange_pose(q) * b, got = urdf.flange_pose(q);
    EXPECT_LT((expected.translation() - got.translation()).norm(), 1e-9);
    EXPECT_LT((expected.linear() - got.linear()).norm(), 1e-9);
  }
}

TEST(Urdf, TheShippedArmsAreTheirUrdfsUpToFixedBaseAndFlangeFrames) {
  grasp::RobotOptions options;
  options.hand = "gripper3";
  const grasp::RobotModel ur5e = grasp::load_robot(testing::data_path("urdf/ur5e_kinematics.urdf"), options);
  EXPECT_EQ(ur5e.arm.links[ur5e.flange].name, "tool0");
  expect_same_chain(grasp::load_robot("ur5e", options), ur5e, 1);
  const grasp::RobotModel panda =
      grasp::load_robot(testing::data_path("urdf/panda_kinematics.urdf"), options);
  EXPECT_EQ(panda.arm.links[panda.flange].name,
            "panda_hand_tcp");  // ties with the fingers, fewer moving joints
  EXPECT_EQ(panda.variables.size(), 7u);
  expect_same_chain(grasp::load_robot("panda", options), panda, 2);
}

TEST(Urdf, AUrdfArmReachesRandomPosesWithinItsLimits) {
  grasp::RobotOptions options;
  options.hand = kGripper;
  const grasp::RobotModel robot = grasp::load_robot(testing::data_path("urdf/ur5e_kinematics.urdf"), options);
  EXPECT_EQ(robot.hand.name, "jaw_gripper");
  const grasp::InverseKinematics ik(robot);
  std::mt19937_64 random(3);
  int solved = 0;
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> q;
    for (int k : robot.variables)
      q.push_back(std::uniform_real_distribution<double>(-2.5, 2.5)(random) *
                  (robot.arm.joints[k].upper > 3 ? 1 : 0.5));
    const Pose target = robot.flange_pose(q);
    const auto solution = ik.solve(robot.base, target);
    if (!solution) continue;
    ++solved;
    const Pose reached = robot.flange_pose(*solution);
    EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-9);
    for (std::size_t v = 0; v < solution->size(); ++v) {
      EXPECT_GE((*solution)[v], robot.arm.joints[robot.variables[v]].lower);
      EXPECT_LE((*solution)[v], robot.arm.joints[robot.variables[v]].upper);
    }
  }
  EXPECT_GE(solved, 8);
}

}  // namespace
}  // namespace graspkit
