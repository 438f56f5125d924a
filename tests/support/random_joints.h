// Random arm configurations within the joint limits, for tests that need poses an arm surely reaches.
#pragma once

#include <graspkit/grasp/robots/robot_model.h>

#include <random>
#include <vector>

namespace graspkit::testing {

/// One value per variable of `robot`, uniform within its limits.
inline std::vector<double> random_joints(const grasp::RobotModel& robot, std::mt19937_64& random) {
  std::vector<double> q;
  for (int v : robot.variables)
    q.push_back(
        std::uniform_real_distribution<double>(robot.arm.joints[v].lower, robot.arm.joints[v].upper)(random));
  return q;
}

}  // namespace graspkit::testing
