// Robots, inverse kinematics and reachability: the shipped arms against their published kinematics written
// out here independently, IK round trips, limits, refusals, and bad robot files.
#include <graspkit/common/error.h>
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/descriptions/robot_loading.h>
#include <graspkit/grasp/robots/inverse_kinematics.h>
#include <graspkit/grasp/robots/robot_reach.h>

#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>

namespace graspkit {
namespace {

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

std::vector<double> random_joints(const RobotModel& robot, std::mt19937_64& random) {
  std::vector<double> q;
  for (int v : robot.variables)
    q.push_back(
        std::uniform_real_distribution<double>(robot.arm.joints[v].lower, robot.arm.joints[v].upper)(random));
  return q;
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

// Poses the arm reaches (from random joint values) are solved to 1e-9 m and rad, within the limits; the
// closed form of the UR5e returns its eight solutions.
TEST(InverseKinematics, RoundTripsWithinTheLimits) {
  for (const char* name : {"ur5e", "panda", "human"}) {
    RobotModel robot = grasp::load_robot(name);
    robot.base = grasp::base_pose(0.3, -0.2, 0.1, 0.7);
    grasp::IkOptions options;
    options.starts = 24;
    const grasp::InverseKinematics ik(robot, options);
    std::mt19937_64 random(11);
    int solved = 0;
    for (int k = 0; k < 60; ++k) {
      const Pose target = robot.flange_pose(random_joints(robot, random));
      const auto solutions = ik.solve_all(robot.base, target);
      if (solutions.empty()) continue;
      ++solved;
      for (const std::vector<double>& q : solutions) {
        const Pose reached = robot.flange_pose(q);
        EXPECT_LE((reached.translation() - target.translation()).norm(), 1e-9) << name;
        EXPECT_LE(Eigen::AngleAxisd(reached.linear().transpose() * target.linear()).angle(), 1e-9) << name;
        for (std::size_t v = 0; v < q.size(); ++v) {
          EXPECT_GE(q[v], robot.arm.joints[robot.variables[v]].lower) << name;
          EXPECT_LE(q[v], robot.arm.joints[robot.variables[v]].upper) << name;
        }
      }
      if (std::string(name) == "ur5e") {
        EXPECT_GE(solutions.size(), 2u) << "the closed form finds the other branches too";
      }
    }
    EXPECT_GE(solved, std::string(name) == "ur5e" ? 60 : 57) << name;
  }
}

TEST(InverseKinematics, BeyondTheArmIsRefused) {
  for (const char* name : {"ur5e", "panda", "human"}) {
    const RobotModel robot = grasp::load_robot(name);
    Pose far = Pose::Identity();
    far.translation() = Vec3(robot.reach + 0.2, 0, 0);
    EXPECT_FALSE(grasp::InverseKinematics(robot).solve(robot.base, far)) << name;
    const grasp::RobotReach reach(robot);
    EXPECT_FALSE(reach.may_reach(far * robot.mount)) << name;
    const geometry::SurfaceQueries nothing(
        testing::translated(testing::box(0.01, 0.01, 0.01), Vec3(5, 5, 5)));
    grasp::CollisionWorld world;
    world.object = &nothing;
    EXPECT_FALSE(reach.reach(far * robot.mount, world)) << name;
  }
}

// The arm's links join the collision test: the rest posture's palm is reached (by the rest posture or another
// of the eight solutions), but not with a ball at the shoulder, which every solution's shoulder link passes
// through.
TEST(RobotReach, ArmLinksMustKeepOutOfObstacles) {
  const RobotModel robot = grasp::load_robot("ur5e");
  const Pose palm = robot.flange_pose(robot.rest) * robot.mount;
  const grasp::RobotReach reach(robot);
  const geometry::SurfaceQueries far_away(testing::translated(testing::box(0.01, 0.01, 0.01), Vec3(5, 5, 5)));
  grasp::CollisionWorld world;
  world.object = &far_away;
  const auto clear = reach.reach(palm, world);
  ASSERT_TRUE(clear);
  EXPECT_LE(
      (robot.flange_pose(clear->joints).translation() - robot.flange_pose(robot.rest).translation()).norm(),
      1e-9);
  EXPECT_LE((clear->flange.translation() - robot.flange_pose(robot.rest).translation()).norm(), 1e-9);
  world.obstacles.add_spheres({{robot.base * Vec3(0, 0, 0.1625), 0.03}});
  EXPECT_FALSE(reach.reach(palm, world));
  // The base may stand on a table, but not in the object.
  const geometry::SurfaceQueries table(testing::translated(testing::box(2, 2, 0.02), Vec3(-1, -1, -0.02)));
  world.obstacles = {};
  world.obstacles.meshes.push_back(&table);
  EXPECT_TRUE(reach.reach(palm, world));
}

// Two robots' clearance down their sphere trees equals brute force over every pair of their spheres, whether
// they stand apart or reach into each other (negative: overlapping), the hands open or closed.
TEST(RobotReach, ClearanceOfTwoRobotsIsTheirSpheresLeastDistance) {
  RobotModel a = grasp::load_robot("ur5e"), b = grasp::load_robot("panda");
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(0, 1);
  int overlapping = 0;
  for (int k = 0; k < 40; ++k) {
    a.base = grasp::base_pose(-0.4 + 0.3 * unit(random), 0, 0, 0);
    b.base = grasp::base_pose(0.4 - 0.3 * unit(random), 0.1, 0, M_PI);
    std::vector<double> fingers_a(a.hand.joints.size()), fingers_b(b.hand.joints.size());
    for (std::size_t j = 0; j < fingers_a.size(); ++j)
      fingers_a[j] =
          a.hand.joints[j].lower + unit(random) * (a.hand.joints[j].upper - a.hand.joints[j].lower);
    const grasp::PosedRobot first(a, {random_joints(a, random), Pose::Identity()}, fingers_a);
    const grasp::PosedRobot second(b, {random_joints(b, random), Pose::Identity()}, fingers_b);
    double least = std::numeric_limits<double>::infinity();
    for (const grasp::Sphere& s : first.spheres())
      for (const grasp::Sphere& t : second.spheres())
        least = std::min(least, (s.center - t.center).norm() - s.radius - t.radius);
    EXPECT_NEAR(grasp::clearance(first, second), least, 1e-12);
    overlapping += least < 0;
  }
  EXPECT_GT(overlapping, 3);
  EXPECT_LT(overlapping, 37);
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
