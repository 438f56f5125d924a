// Loading a robot (SPEC §10, §14): a shipped robot by name, a JSON description (DH table or links and joints)
// or a URDF, with the hand on its flange, into a RobotModel.
#pragma once

#include "../robots/robot_model.h"

#include <string>
#include <vector>

namespace graspkit::grasp {

struct RobotOptions {
  std::string hand;       // a hand name or file; empty: the robot's default hand
  double height = 0;      // a person's body height (m) for robots that scale with it (human); 0: the file's
  double hand_scale = 0;  // 0: 1, or as the body height scales the hand
  std::vector<std::string> package_paths;  // for URDF robots and hands (HandOptions::package_paths)
  std::string hand_config;                 // a URDF hand's sidecar (HandOptions::config)
};

/// Reads a robot description: `name_or_path` is a file (JSON, or URDF: urdf_import.h), or the name of a
/// shipped robot looked up in $GRASPKIT_ROBOTS, then the source tree, then the installed
/// share/graspkit/robots. Throws graspkit::Error naming the file and the problem.
RobotModel load_robot(const std::string& name_or_path, const RobotOptions& options = {});

/// The names of the shipped robots.
std::vector<std::string> shipped_robots();

}  // namespace graspkit::grasp
