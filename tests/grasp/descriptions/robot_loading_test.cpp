// Robots, inverse kinematics and reachability: the shipped arms against their published kinematics written
// out here independently, IK round trips, limits, refusals, and bad robot files.
#include <graspkit/common/error.h>
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/descriptions/robot_loading.h>
#include <graspkit/grasp/robots/inverse_kinematics.h>
#include <graspkit/grasp/robots/robot_reach.h>

#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include "support/random_joints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>

namespace graspkit {
namespace {

using testing::random_joints;

using geometry::Vec3;
using grasp::Pose;
using grasp::RobotModel;

Eigen::Matrix4d rot_z(double t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<2, 2>(0, 0) << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  return m;
}
Eigen::Matrix4d rot_x(double t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<2, 2>(1, 1) << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  return m;
}
Eigen::Matrix4d trans(double x, double z) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 3) = x;
  m(2, 3) = z;
  return m;
}

// SPEC §10: UR5e standard DH, T_i = RotZ(θ) TransZ(d) TransX(a) RotX(α); the flange is frame 6.
Eigen::Matrix4d ur5e_flange(const std::vector<double>& q) {
  const double d[6] = {0.1625, 0, 0, 0.1333, 0.0997, 0.0996}, a[6] = {0, -0.425, -0.3922, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 6; ++i) m = m * rot_z(q[i]) * trans(0, d[i]) * trans(a[i], 0) * rot_x(alpha[i]);
  return m;
}

// Panda, Craig's DH, T_i = RotX(α) TransX(a) RotZ(θ) TransZ(d), then 0.107 m along z to the flange.
Eigen::Matrix4d panda_flange(const std::vector<double>& q) {
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088}, d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[7] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 7; ++i) m = m * rot_x(alpha[i]) * trans(a[i], 0) * rot_z(q[i]) * trans(0, d[i]);
  return m * trans(0, 0.107);
}

TEST(Robots, ShippedArmsFollowTheirPublishedKinematicsAndLimits) {
  const RobotModel ur5e = grasp::load_robot("ur5e"), panda = grasp::load_robot("panda");
  ASSERT_EQ(ur5e.variables.size(), 6u);
  ASSERT_EQ(panda.variables.size(), 7u);
  EXPECT_EQ(ur5e.hand.name, "barrett");
  EXPECT_NEAR(ur5e.arm.joints[ur5e.variables[2]].upper, M_PI, 1e-15);  // the elbow ±π, the others ±2π
  EXPECT_NEAR(ur5e.arm.joints[ur5e.variables[0]].upper, 2 * M_PI, 1e-15);
  EXPECT_EQ(panda.arm.joints[panda.variables[3]].upper, -0.0698);
  EXPECT_EQ(panda.arm.joints[panda.variables[5]].upper, 3.7525);
  std::mt19937_64 random(3);
  for (int k = 0; k < 50; ++k) {
    const std::vector<double> q = random_joints(ur5e, random), p = random_joints(panda, random);
    EXPECT_LE((ur5e.flange_pose(q).matrix() - ur5e_flange(q)).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LE((panda.flange_pose(p).matrix() - panda_flange(p)).cwiseAbs().maxCoeff(), 1e-14);
  }
}

// A person's arm: the AAOS ranges, the segments as fractions of body height, the hand scaled with it.
TEST(Robots, HumanArmScalesWithBodyHeight) {
  const RobotModel person = grasp::load_robot("human");
  const double degrees[7][2] = {{-60, 180}, {0, 180}, {-90, 70}, {0, 150}, {-80, 80}, {-70, 80}, {-20, 30}};
  const char* names[7] = {"shoulder_flexion",  "shoulder_abduction", "shoulder_rotation", "elbow_flexion",
                          "forearm_pronation", "wrist_flexion",      "wrist_deviation"};
  ASSERT_EQ(person.variables.size(), 7u);
  for (int k = 0; k < 7; ++k) {
    const grasp::Joint& joint = person.arm.joints[person.variables[k]];
    EXPECT_EQ(joint.name, names[k]);
    EXPECT_NEAR(joint.lower, degrees[k][0] * M_PI / 180, 1e-12);
    EXPECT_NEAR(joint.upper, degrees[k][1] * M_PI / 180, 1e-12);
  }
  // Hanging straight, the wrist is (0.186 + 0.146) H below the shoulder.
  EXPECT_NEAR(person.flange_pose(std::vector<double>(7, 0.0)).translation().z(), -0.332 * 1.75, 1e-9);
  grasp::RobotOptions tall;
  tall.height = 2.0;
  const RobotModel bigger = grasp::load_robot("human", tall);
  EXPECT_NEAR(bigger.flange_pose(std::vector<double>(7, 0.0)).translation().z(), -0.332 * 2.0, 1e-9);
  EXPECT_NEAR(bigger.hand.length, 0.108 * 2.0, 1e-9);
  EXPECT_NEAR(person.hand.length, 0.108 * 1.75, 1e-9);
  tall.height = 1.8;
  EXPECT_THROW(grasp::load_robot("ur5e", tall), Error) << "an industrial arm has no body height";
}

TEST(Robots, BadDescriptionsAreClearErrors) {
  EXPECT_THROW(grasp::load_robot("no_such_robot"), Error);
  const std::string dir = testing::temp_dir("robot_errors");
  const auto fails = [&](const std::string& text, const std::string& expected) {
    const std::string file = dir + "/bad.json";
    std::ofstream(file) << text;
    try {
      grasp::load_robot(file);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("bad.json"), std::string::npos) << message;
      EXPECT_NE(message.find(expected), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
    }
  };
  fails("{not json", "not JSON");
  const std::string arm =
      R"({"name": "arm", "links": [{"name": "base"}, {"name": "a", "capsules": [[0,0,0,0,0,0.3,0.04]]}],
      "joints": [{"name": "j", "parent": "base", "child": "a", "lower": -1, "upper": 1}], "flange": {"name": "a"},
      "default_hand": "barrett", "rest": [0]})";
  EXPECT_NO_THROW({
    std::ofstream(dir + "/good.json") << arm;
    grasp::load_robot(dir + "/good.json");
  });
  fails(
      R"({"name": "arm", "links": [{"name": "base"}], "joints": [{"name": "j", "parent": "base", "child": "nowhere",
      "lower": 0, "upper": 1}], "flange": {"name": "base"}, "default_hand": "barrett", "rest": []})",
      "nowhere");
  fails(R"({"name": "arm", "links": [{"name": "base"}, {"name": "a", "capsules": [[0,0,0,0,0,0.3,-0.04]]}],
      "joints": [{"name": "j", "parent": "base", "child": "a", "lower": -1, "upper": 1}], "flange": {"name": "a"},
      "default_hand": "barrett", "rest": [0]})",
        "positive");
  fails(R"({"name": "arm", "links": [{"name": "base"}, {"name": "a"}],
      "joints": [{"name": "j", "parent": "base", "child": "a", "lower": "low", "upper": 1}], "flange": {"name": "a"},
      "default_hand": "barrett", "rest": [0]})",
        "number");
  fails(R"({"name": "arm", "links": [{"name": "base"}, {"name": "a"}],
      "joints": [{"name": "j", "parent": "base", "child": "a", "lower": -1, "upper": 1e999}], "flange": {"name": "a"},
      "default_hand": "barrett", "rest": [0]})",
        "");
  fails(R"({"name": "arm", "links": [{"name": "base"}, {"name": "a"}],
      "joints": [{"name": "j", "parent": "base", "child": "a", "lower": -1, "upper": 1}], "flange": {"name": "a"},
      "default_hand": "barrett", "rest": [2]})",
        "beyond its limits");
  fails(R"({"name": "arm", "dh": "standard", "ik": "ur", "base": {"name": "b"},
      "chain": [{"name": "j", "link": "l", "d": 0.1, "lower": -1, "upper": 1}], "flange": {"name": "f"},
      "default_hand": "barrett", "rest": [0]})",
        "Universal Robots");
}

}  // namespace
}  // namespace graspkit
