#include "robot_model.h"

#include <cmath>

namespace graspkit::grasp {

std::vector<double> RobotModel::joint_values(const std::vector<double>& values) const {
  std::vector<double> all(arm.joints.size(), 0.0);
  for (std::size_t v = 0; v < variables.size(); ++v) all[variables[v]] = values[v];
  arm.apply_mimics(all);
  return all;
}

std::vector<Pose> RobotModel::link_poses(const std::vector<double>& values) const {
  return arm.link_poses(base, joint_values(values));
}

Pose RobotModel::flange_pose(const std::vector<double>& values) const { return link_poses(values)[flange]; }

Pose base_pose(double x, double y, double z, double yaw) {
  Pose p(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  p.translation() = Vec3(x, y, z);
  return p;
}

Pose facing_base(const RobotModel& robot, const geometry::BoundingBox& box, int side) {
  const Vec3 centre = 0.5 * (box.min + box.max);
  const double sign = side < 0 ? -1.0 : 1.0;
  return base_pose(centre.x() + sign * robot.placement_distance, centre.y(),
                   box.min.z() + robot.placement_height, side < 0 ? 0.0 : M_PI);
}

}  // namespace graspkit::grasp
