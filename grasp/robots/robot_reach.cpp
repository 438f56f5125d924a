#include "robot_reach.h"

#include <algorithm>
#include <limits>
#include <tuple>

namespace graspkit::grasp {
namespace {

// A link's sphere tree posed in the world.
struct PosedLink {
  const Link* link;
  const Pose* pose;
  Sphere node(int k) const { return {*pose * link->tree[k].sphere.center, link->tree[k].sphere.radius}; }
};

// The least distance between two posed links' spheres if below `least`, else `least`: down both trees at once
// (the larger sphere split, the nearer pair first), pairs of nodes no nearer than `least` left.
double link_clearance(const PosedLink& a, const PosedLink& b, double least) {
  struct Pair {
    int i, j;
    double gap;
  };
  std::vector<Pair> stack{{0, 0, gap(a.node(0), b.node(0))}};
  while (!stack.empty()) {
    const Pair p = stack.back();
    stack.pop_back();
    if (p.gap >= least) continue;
    const SphereNode &na = a.link->tree[p.i], &nb = b.link->tree[p.j];
    if (na.leaf() && nb.leaf()) {
      least = p.gap;
      continue;
    }
    const bool split_a = !na.leaf() && (nb.leaf() || na.sphere.radius >= nb.sphere.radius);
    Pair children[2];
    for (int c = 0; c < 2; ++c) {
      const int i = split_a ? na.children[c] : p.i, j = split_a ? p.j : nb.children[c];
      children[c] = {i, j, gap(a.node(i), b.node(j))};
    }
    if (children[0].gap < children[1].gap) std::swap(children[0], children[1]);
    stack.insert(stack.end(), {children[0], children[1]});
  }
  return least;
}

void append_spheres(const KinematicTree& tree, const std::vector<Pose>& poses, double margin,
                    std::vector<Sphere>& out) {
  for (std::size_t l = 0; l < tree.links.size(); ++l)
    for (const Sphere& s : tree.links[l].spheres) out.push_back({poses[l] * s.center, s.radius + margin});
}

IkOptions quick(IkOptions o) {
  o.starts = 2;
  o.solutions = 1;
  o.fallback = false;
  return o;
}

}  // namespace

RobotReach::RobotReach(const RobotModel& robot, const IkOptions& options)
    : robot_(robot),
      ik_(robot, options),
      probe_(robot, quick(options)),
      mount_inverse_(robot.mount.inverse()),
      standing_(robot.arm.links.size(), false) {
  standing_[0] = true;
  for (const Joint& j : robot.arm.joints)  // parents first
    if (j.type == JointType::fixed && standing_[j.parent]) standing_[j.child] = true;
}

bool RobotReach::may_reach(const Pose& palm) const {
  return ((palm * mount_inverse_).translation() - robot_.base.translation()).norm() <=
         robot_.reach * (1 + 1e-12);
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

PosedRobot::PosedRobot(const RobotModel& r, const ArmConfiguration& configuration,
                       const std::vector<double>& hand_joints)
    : robot(&r),
      arm(r.link_poses(configuration.joints)),
      hand(r.hand.link_poses(arm[r.flange] * r.mount, hand_joints)) {}

std::vector<Sphere> PosedRobot::spheres(double margin) const {
  std::vector<Sphere> out;
  append_spheres(robot->arm, arm, margin, out);
  append_spheres(robot->hand, hand, margin, out);
  return out;
}

double clearance(const PosedRobot& a, const PosedRobot& b) {
  const auto links = [](const PosedRobot& r) {
    std::vector<PosedLink> out;
    const std::pair<const KinematicTree*, const std::vector<Pose>*> trees[] = {{&r.robot->arm, &r.arm},
                                                                               {&r.robot->hand, &r.hand}};
    for (const auto& [tree, poses] : trees)
      for (std::size_t l = 0; l < tree->links.size(); ++l)
        if (!tree->links[l].tree.empty()) out.push_back({&tree->links[l], &(*poses)[l]});
    return out;
  };
  const std::vector<PosedLink> first = links(a), second = links(b);
  // The link pairs nearest by their bounding spheres first: the least found soon leaves most of the others.
  std::vector<std::tuple<double, int, int>> pairs;
  for (std::size_t i = 0; i < first.size(); ++i)
    for (std::size_t j = 0; j < second.size(); ++j)
      pairs.emplace_back(gap(first[i].node(0), second[j].node(0)), int(i), int(j));
  std::sort(pairs.begin(), pairs.end());
  double least = std::numeric_limits<double>::infinity();
  for (const auto& [bound, i, j] : pairs) {
    if (bound >= least) break;
    least = link_clearance(first[i], second[j], least);
  }
  return least;
}

}  // namespace graspkit::grasp
