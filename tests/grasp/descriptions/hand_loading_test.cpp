// Loading hands: the shipped ones, their couplings and scale, and every malformed description a clear error.
#include <graspkit/common/error.h>
#include <graspkit/grasp/descriptions/hand_loading.h>

#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace graspkit {
namespace {

using geometry::Vec3;
using grasp::HandModel;

double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

TEST(HandLoading, ShippedHandsLoadAndTheirCapsulesCoverTheMeshes) {
  for (const std::string& name : grasp::shipped_hands()) {
    const HandModel hand = grasp::load_hand(name);
    EXPECT_EQ(hand.name, name);
    EXPECT_FALSE(hand.fingers.empty()) << name;
    for (const grasp::Link& link : hand.links) {
      ASSERT_FALSE(link.spheres.empty()) << name << " " << link.name;
      // The collision capsules contain every vertex of the visual mesh (else the check of a posed mesh could
      // see a penetration the planner did not).
      for (const Vec3& v : link.mesh.vertices) {
        double inside = 1e9;
        for (const grasp::Capsule& c : link.capsules)
          inside = std::min(inside, segment_distance(v, c.a, c.b) - c.radius);
        ASSERT_LE(inside, 1e-9) << name << " " << link.name;
      }
      // And the spheres contain the capsules: sample each capsule's surface.
      for (const grasp::Capsule& c : link.capsules) {
        const Vec3 axis = (c.b - c.a).norm() > 0 ? Vec3((c.b - c.a).normalized()) : Vec3::UnitZ();
        const Vec3 u = axis.unitOrthogonal(), w = axis.cross(u);
        for (int i = 0; i <= 20; ++i)
          for (int k = 0; k < 12; ++k) {
            const Vec3 p = c.a + (i / 20.0) * (c.b - c.a) +
                           c.radius * (std::cos(k * 0.5236) * u + std::sin(k * 0.5236) * w);
            bool covered = false;
            for (const grasp::Sphere& s : link.spheres) covered |= (p - s.center).norm() <= s.radius + 1e-12;
            ASSERT_TRUE(covered) << name << " " << link.name;
          }
      }
    }
  }
}

TEST(HandLoading, BarrettCouplingAndScale) {
  const HandModel hand = grasp::load_hand("barrett");
  const int j12 = hand.joint_index("j12"), j13 = hand.joint_index("j13"), j21 = hand.joint_index("j21");
  std::vector<double> values = hand.open_configuration(hand.postures[1]);  // spread 30°
  values[j12] = 1.22;
  hand.apply_mimics(hand.postures[1], values);
  EXPECT_NEAR(values[j13], 1.22 * 0.84 / 2.44, 1e-6);  // the URDF's mimic ratio
  EXPECT_NEAR(values[j21], 0.5236, 1e-12);             // fingers 1 and 2 spread together
  const HandModel doubled = grasp::load_hand("barrett", 2.0);
  const auto a = hand.link_poses(grasp::Pose::Identity(), values);
  const auto b = doubled.link_poses(grasp::Pose::Identity(), values);
  for (std::size_t l = 0; l < a.size(); ++l)
    EXPECT_NEAR((2 * a[l].translation() - b[l].translation()).norm(), 0, 1e-12);
}

TEST(HandLoading, BadDescriptionsAreClearErrors) {
  EXPECT_THROW(grasp::load_hand("no_such_hand"), Error);
  const std::string dir = testing::temp_dir("hand_errors");
  const std::string file = dir + "/bad.json";
  std::ofstream(file)
      << "{\"name\": \"x\", \"links\": [{\"name\": \"palm\"}], \"joints\": [{\"name\": \"j\", "
         "\"parent\": \"palm\", \"child\": \"nowhere\", \"lower\": 0, \"upper\": 1}]}";
  try {
    grasp::load_hand(file);
    FAIL() << "accepted a joint to an unknown link";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
  }
  std::ofstream(file) << "not json";
  EXPECT_THROW(grasp::load_hand(file), Error);
  // Found by fuzz_hand: a capsule thin for its length once overflowed the count of its collision spheres.
  std::ofstream(file)
      << R"({"name": "x", "links": [{"name": "palm", "capsules": [[0, 0, 0, 1, 0, 0, 1e-300]]}]})";
  try {
    grasp::load_hand(file);
    FAIL() << "accepted a capsule of 1 m and radius 1e-300 m";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("collision spheres"), std::string::npos) << e.what();
  }
  EXPECT_THROW(grasp::load_hand("barrett", -1.0), Error);
  // A fingertip approach needs three active fingertips to be level with.
  std::ofstream(file)
      << R"({"name": "two", "links": [{"name": "palm", "capsules": [[0, 0, 0, 0.05, 0, 0, 0.01]]},
    {"name": "a", "capsules": [[0, 0, 0, 0.04, 0, 0, 0.008]]}, {"name": "b", "capsules": [[0, 0, 0, 0.04, 0, 0, 0.008]]}],
    "joints": [{"name": "ja", "parent": "palm", "child": "a", "xyz": [0, 0.02, 0], "lower": 0, "upper": 1.5},
               {"name": "jb", "parent": "palm", "child": "b", "xyz": [0, -0.02, 0], "lower": 0, "upper": 1.5}],
    "fingers": [{"name": "a", "joint": "ja"}, {"name": "b", "joint": "jb"}],
    "postures": [{"name": "pinch", "values": {"ja": 0.5, "jb": 0.5}, "approach": "fingertips"}]})";
  try {
    grasp::load_hand(file);
    FAIL() << "accepted a fingertip approach of two fingers";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("three active fingers"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspkit
