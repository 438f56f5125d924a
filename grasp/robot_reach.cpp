#include "robot_reach.h"

#include <limits>

namespace graspkit::grasp {
namespace {

// Each capsule of each link of a tree, posed, against each of another's.
double tree_clearance(const KinematicTree& a, const std::vector<Pose>& pa, const KinematicTree& b, const std::vector<Pose>& pb) {
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.links.size(); ++i)
    for (const Capsule& ca : a.links[i].capsules)
      for (std::size_t j = 0; j < b.links.size(); ++j)
        for (const Capsule& cb : b.links[j].capsules) least = std::min(least, capsule_distance(ca, pa[i], cb, pb[j]));
  return least;
}

void append_spheres(const KinematicTree& tree, const std::vector<Pose>& poses, double margin, std::vector<Sphere>& out) {
  for (std::size_t l = 0; l < tree.links.size(); ++l)
    for (const Sphere& s : tree.links[l].spheres) out.push_back({poses[l] * s.center, s.radius + margin});
}

}  // namespace

namespace {

IkOptions quick(IkOptions o) {
  o.starts = 2;
  o.solutions = 1;
  o.fallback = false;
  return o;
}

}  // namespace

RobotReach::RobotReach(const RobotModel& robot, const IkOptions& options)
    : robot_(robot), ik_(robot, options), probe_(robot, quick(options)), mount_inverse_(robot.mount.inverse()),
      standing_(robot.arm.links.size(), false) {
  standing_[0] = true;
  for (const Joint& j : robot.arm.joints)  // parents first
    if (j.type == JointType::fixed && standing_[j.parent]) standing_[j.child] = true;
}

bool RobotReach::may_reach(const Pose& palm) const {
  return ((palm * mount_inverse_).translation() - robot_.base.translation()).norm() <= robot_.reach * (1 + 1e-12);
}

bool RobotReach::arm_clear(const std::vector<Pose>& poses, const CollisionWorld& world) const {
  for (std::size_t l = 0; l < robot_.arm.links.size(); ++l) {
    const Link& link = robot_.arm.links[l];
    if (link.spheres.empty()) continue;
    const bool environment = !standing_[l];
    if (world.admits({poses[l] * link.bound().center, link.bound().radius}, environment)) continue;
    for (const Sphere& s : link.spheres)
      if (!world.admits({poses[l] * s.center, s.radius}, environment)) return false;
  }
  return true;
}

std::optional<ArmConfiguration> RobotReach::reach(const Pose& palm, const CollisionWorld& world) const {
  if (!may_reach(palm)) return std::nullopt;
  const Pose flange = palm * mount_inverse_;
  // The solutions nearest the rest posture first; the first whose links keep clear.
  for (std::vector<double>& joints : ik_.solve_all(robot_.base, flange)) {
    const std::vector<Pose> poses = robot_.link_poses(joints);
    if (arm_clear(poses, world)) return ArmConfiguration{std::move(joints), poses[robot_.flange]};
  }
  return std::nullopt;
}

bool RobotReach::reachable(const Pose& palm) const {
  return may_reach(palm) && probe_.solve(robot_.base, palm * mount_inverse_).has_value();
}

std::vector<Vec3> RobotReach::approach_directions(const Vec3& point) const {
  const Vec3 down = -Vec3::UnitZ();
  Vec3 forward = point - robot_.base.translation();
  forward.z() = 0;
  if (!(forward.norm() > 1e-9)) return {down};
  forward.normalize();
  return {forward, down, (forward + down).normalized()};
}

PosedRobot::PosedRobot(const RobotModel& r, const ArmConfiguration& configuration, const std::vector<double>& hand_joints)
    : robot(&r), arm(r.link_poses(configuration.joints)), hand(r.hand.link_poses(arm[r.flange] * r.mount, hand_joints)) {}

std::vector<Sphere> PosedRobot::spheres(double margin) const {
  std::vector<Sphere> out;
  append_spheres(robot->arm, arm, margin, out);
  append_spheres(robot->hand, hand, margin, out);
  return out;
}

double clearance(const PosedRobot& a, const PosedRobot& b) {
  return std::min({tree_clearance(a.robot->arm, a.arm, b.robot->arm, b.arm), tree_clearance(a.robot->arm, a.arm, b.robot->hand, b.hand),
                   tree_clearance(a.robot->hand, a.hand, b.robot->arm, b.arm),
                   tree_clearance(a.robot->hand, a.hand, b.robot->hand, b.hand)});
}

}  // namespace graspkit::grasp
