// Inverse kinematics of the shipped arms: poses of random configurations are reached within the limits, poses
// beyond an arm's reach are refused.
#include <graspkit/common/error.h>
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/descriptions/robot_loading.h>
#include <graspkit/grasp/robots/inverse_kinematics.h>
#include <graspkit/grasp/robots/robot_reach.h>

#include "support/mesh_generators.h"

#include "support/random_joints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace graspkit {
namespace {

using testing::random_joints;

using geometry::Vec3;
using grasp::Pose;
using grasp::RobotModel;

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

}  // namespace
}  // namespace graspkit
