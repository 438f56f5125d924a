// Finger contacts: each finger of an articulated hand closes until a link touches, and its contact is then on
// the surface with the normal of a sphere's surface; a finger with nothing in reach closes to its limit;
// sliding jaws centre on a box off their middle; pads touch along a face a little off parallel; the gripper3
// placement puts its three fingertips on a cylinder, P1 and P2 on one side and P3 across, and both tips of
// the pair on a flat face of a slab.
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/grasp/hands/finger_contacts.h>

#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <set>

namespace graspkit {
namespace {

using grasp::Pose;
using grasp::Vec3;

TEST(FingerContacts, FingersCloseOntoASphereInFrontOfThePalm) {
  const grasp::HandModel hand = grasp::load_hand("barrett");
  const grasp::Posture& posture = hand.postures.front();
  const double radius = 0.03;
  // A sphere on the approach axis, just clear of the open hand.
  const Vec3 centre = hand.approach * Vec3(0, 0, radius + 0.02);
  const geometry::SurfaceQueries sphere(testing::translated(testing::uv_sphere(radius, 24, 48), centre));
  grasp::CollisionWorld world;
  world.object = &sphere;
  int touched = 0;
  for (std::size_t f = 0; f < hand.fingers.size(); ++f) {
    if (!hand.fingers[f].active) continue;
    std::vector<double> values = hand.open_configuration(posture);
    const grasp::ClosingResult r =
        grasp::close_finger(hand, posture, int(f), Pose::Identity(), values, world);
    ASSERT_EQ(r.outcome, grasp::FingerOutcome::touched) << hand.fingers[f].name;
    ++touched;
    for (const grasp::FingerContact& c : r.contacts) {
      EXPECT_EQ(c.finger, int(f));
      EXPECT_LE(sphere.closest(c.contact.position).distance, 1e-9);
      // The mesh's facets are within 0.1 mm of the true sphere: its normal is nearly radial.
      EXPECT_GT(c.contact.normal.dot((c.contact.position - centre).normalized()), 0.99);
    }
    // The finger moved from its open value towards its closed one, within its range.
    const grasp::Finger& finger = hand.fingers[f];
    EXPECT_GE((values[finger.joint] - finger.open) * (finger.closed - finger.open), 0);
    EXPECT_LE(std::abs(values[finger.joint] - finger.open), std::abs(finger.closed - finger.open) + 1e-12);
  }
  EXPECT_GE(touched, 3);
  // The same sphere far to the side: every finger closes to its limit.
  const geometry::SurfaceQueries far(
      testing::translated(testing::uv_sphere(radius, 12, 24), centre + Vec3(1, 0, 0)));
  world.object = &far;
  std::vector<double> values = hand.open_configuration(posture);
  EXPECT_EQ(grasp::close_finger(hand, posture, 0, Pose::Identity(), values, world).outcome,
            grasp::FingerOutcome::missed);
}

// The fixture's jaws slide along y, 0.1 m apart when open; a 3 cm box 7 mm off their middle. Centring moves
// the palm along y only, by about the offset (the jaws' proxies are not mirror images), and both jaws then
// touch the box's faces at one drive value, to rounding.
TEST(FingerContacts, SlidingJawsCentreOnABoxOffTheirMiddle) {
  const grasp::HandModel hand = grasp::load_hand(testing::data_path("urdf/jaw_gripper.urdf"));
  const grasp::Posture& posture = hand.postures.front();
  const double offset = 0.007;
  const geometry::SurfaceQueries box(
      testing::translated(testing::box(0.01, 0.03, 0.03), Vec3(-0.005, offset - 0.015, 0.055)));
  grasp::CollisionWorld world;
  world.object = &box;
  const std::vector<double> open = hand.open_configuration(posture);
  const std::optional<Pose> centred = grasp::centre_jaws(hand, posture, 0, Pose::Identity(), open, world);
  ASSERT_TRUE(centred.has_value());
  EXPECT_EQ(centred->translation().x(), 0);
  EXPECT_EQ(centred->translation().z(), 0);
  EXPECT_NEAR(centred->translation().y(), offset, 1e-3);
  EXPECT_TRUE(centred->linear().isIdentity(0));
  std::vector<double> values = open;
  const grasp::ClosingResult r = grasp::close_finger(hand, posture, 0, *centred, values, world);
  ASSERT_EQ(r.outcome, grasp::FingerOutcome::touched);
  std::set<int> links;
  for (const grasp::FingerContact& c : r.contacts) {
    links.insert(c.link);
    EXPECT_LE(box.closest(c.contact.position).distance, 1e-12);
    EXPECT_NEAR(std::abs(c.contact.position.y() - offset), 0.015, 1e-12) << "on the faces across the jaws";
  }
  EXPECT_EQ(links, (std::set<int>{hand.link_index("left_jaw"), hand.link_index("right_jaw")}));
  // Every proxy of both jaws outside the box, within a micrometre at the touch.
  const std::vector<Pose> poses = hand.link_poses(*centred, values);
  for (const char* jaw : {"left_jaw", "right_jaw"}) {
    const int l = hand.link_index(jaw);
    double least = 1;
    for (const grasp::Sphere& s : hand.links[l].spheres)
      least = std::min(least, box.closest(poses[l] * s.center).distance - s.radius);
    EXPECT_GE(least, -1e-12) << jaw;
    EXPECT_LE(least, 1e-12) << jaw;
  }
}

// A plate 0.8° off parallel to the fixture's 6 cm pads (a linkage's pads are rarely exactly parallel to a
// face): each jaw first touches at one end, the other end 0.8 mm off. A rubber pad gives that much under a
// grasp's force, so each pad touches along its whole length (with 0.5 mm counted, each pad's contacts
// covered only the end it touched first, at opposite ends: a brim pinched so by a Robotiq 2F-140 was not
// force closure).
TEST(FingerContacts, PadsTouchAlongAFaceALittleOffParallel) {
  const grasp::HandModel hand = grasp::load_hand(testing::data_path("urdf/jaw_gripper.urdf"));
  const grasp::Posture& posture = hand.postures.front();
  geometry::TriangleMesh plate =
      testing::translated(testing::box(0.01, 0.004, 0.08), Vec3(-0.005, -0.002, -0.04));
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.8 * M_PI / 180, Vec3::UnitX()).toRotationMatrix();
  for (Vec3& v : plate.vertices) v = tilt * v + Vec3(0, 0, 0.07);
  const geometry::SurfaceQueries object(plate);
  grasp::CollisionWorld world;
  world.object = &object;
  const std::vector<double> open = hand.open_configuration(posture);
  const std::optional<Pose> centred = grasp::centre_jaws(hand, posture, 0, Pose::Identity(), open, world);
  ASSERT_TRUE(centred.has_value());
  std::vector<double> values = open;
  const grasp::ClosingResult r = grasp::close_finger(hand, posture, 0, *centred, values, world);
  ASSERT_EQ(r.outcome, grasp::FingerOutcome::touched);
  for (const char* jaw : {"left_jaw", "right_jaw"}) {
    double low = 1, high = -1;
    for (const grasp::FingerContact& c : r.contacts)
      if (c.link == hand.link_index(jaw)) {
        EXPECT_TRUE(c.pad);
        EXPECT_LE(object.closest(c.contact.position).distance, 1e-12);
        low = std::min(low, c.contact.position.z()), high = std::max(high, c.contact.position.z());
      }
    EXPECT_GT(high - low, 0.045) << jaw << ": its contacts span the pad's length";
  }
}

TEST(FingerContacts, Gripper3PlacesItsTipsAcrossACylinder) {
  const grasp::HandModel hand = grasp::load_hand("gripper3");
  const double radius = 0.025;
  const geometry::SurfaceQueries cylinder(testing::cylinder(radius, 0.12, 64));  // axis z, from z = 0
  const Vec3 origin(0, 0, 0.06), approach(0, 0, -1), closing(1, 0, 0);
  const auto placed = grasp::place_gripper3(hand, cylinder, origin, approach, closing);
  ASSERT_TRUE(placed.has_value());
  ASSERT_EQ(placed->contacts.size(), 3u);
  for (const grasp::FingerContact& c : placed->contacts) {
    EXPECT_LE(cylinder.closest(c.contact.position).distance, 1e-9);
    EXPECT_NEAR(c.contact.normal.z(), 0, 1e-9) << "on the side wall";
  }
  const Vec3 &p1 = placed->contacts[0].contact.position, &p2 = placed->contacts[1].contact.position,
             &p3 = placed->contacts[2].contact.position;
  EXPECT_NEAR(p1.x(), radius * std::cos(M_PI / 64), 2e-3) << "P1 where the closing line leaves the cylinder";
  EXPECT_NEAR((p2 - p1).norm(), hand.gripper3.separation, 1e-9);
  // The three tips surround the axis: it lies inside their triangle (seen along z).
  const auto side = [](const Vec3& a, const Vec3& b, const Vec3& p) {
    return (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
  };
  const Vec3 axis(0, 0, 0.06);
  const double s1 = side(p1, p2, axis), s2 = side(p2, p3, axis), s3 = side(p3, p1, axis);
  EXPECT_TRUE((s1 > 0 && s2 > 0 && s3 > 0) || (s1 < 0 && s2 < 0 && s3 < 0)) << "the axis outside the tips";
  EXPECT_EQ(placed->contacts[0].finger, placed->contacts[1].finger);
  EXPECT_NE(placed->contacts[2].finger, placed->contacts[0].finger);
  // A line that misses the object places nothing.
  EXPECT_FALSE(grasp::place_gripper3(hand, cylinder, Vec3(0, 0, 1), approach, closing).has_value());
}

TEST(FingerContacts, Gripper3PutsThePairOnAFlatFace) {
  // A 2 cm slab pinched from its side across its thickness: P1 on the top face, P2 there too, 4 cm from it
  // along the face (on the tangent line itself, where walking chords of the circle only grazes a flat face),
  // P3 on the bottom face.
  const grasp::HandModel hand = grasp::load_hand("gripper3");
  const geometry::SurfaceQueries slab(testing::box(0.1, 0.1, 0.02));
  const Vec3 origin(0.08, 0.05, 0.01), approach(-1, 0, 0), closing(0, 0, 1);
  const auto placed = grasp::place_gripper3(hand, slab, origin, approach, closing);
  ASSERT_TRUE(placed.has_value());
  ASSERT_EQ(placed->contacts.size(), 3u);
  for (int k : {0, 1}) {
    EXPECT_NEAR(placed->contacts[k].contact.position.z(), 0.02, 1e-12);
    EXPECT_NEAR(placed->contacts[k].contact.normal.z(), 1, 1e-12);
  }
  EXPECT_NEAR((placed->contacts[1].contact.position - placed->contacts[0].contact.position).norm(),
              hand.gripper3.separation, 1e-9);
  EXPECT_NEAR(placed->contacts[2].contact.position.z(), 0, 1e-12);
  EXPECT_NEAR(placed->contacts[2].contact.normal.z(), -1, 1e-12);
  // A hand file that declares one finger: every tip on it.
  grasp::HandModel one_finger = hand;
  one_finger.fingers.resize(1);
  const auto single = grasp::place_gripper3(one_finger, slab, origin, approach, closing);
  ASSERT_TRUE(single.has_value());
  for (const grasp::FingerContact& c : single->contacts) EXPECT_EQ(c.finger, 0);
}

}  // namespace
}  // namespace graspkit
