#include "kinematic_tree.h"

#include "../../geometry/primitives.h"

#include "../../common/error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace graspkit::grasp {
namespace {

// A joint's child link, from its parent's pose and the joint's value.
void place_child(const Joint& joint, double value, std::vector<Pose>& poses) {
  Pose motion = Pose::Identity();
  if (joint.type == JointType::revolute)
    motion.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
  else if (joint.type == JointType::prismatic)
    motion.translation() = value * joint.axis;
  poses[joint.child] = poses[joint.parent] * joint.origin * motion;
}

// A bound on one capsule's spheres, far above any real link's (a finger is tens), so that a file with a
// kilometre-long or nanometre-thin capsule gets an error rather than exhausting memory.
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
constexpr int kMaxSpheresPerCapsule = 1000;  // see CMakeLists.txt
#else
constexpr int kMaxSpheresPerCapsule = 100000;
#endif

}  // namespace

// Spheres along the axis, of radius r + b (b = min(0.5 mm, r/4)) and at most 2·√((r + b)² − r²) apart: their
// union contains the capsule and stands out of it by at most b.
void cover_with_spheres(Link& link) {
  link.spheres.clear();
  for (const Capsule& c : link.capsules) {
    const double length = (c.b - c.a).norm();
    const double grown = c.radius + std::min(0.0005, 0.25 * c.radius);
    const double longest = 2 * std::sqrt(grown * grown - c.radius * c.radius);
    const double needed = length > 0 ? std::ceil(length / longest) : 0;
    if (!(needed <= kMaxSpheresPerCapsule))
      throw Error("a capsule of length " + std::to_string(length) + " m and radius " +
                  std::to_string(c.radius) + " m needs more than " + std::to_string(kMaxSpheresPerCapsule) +
                  " collision spheres");
    const int steps = int(needed);
    for (int k = 0; k <= steps; ++k)
      link.spheres.push_back({steps ? Vec3(c.a + (double(k) / steps) * (c.b - c.a)) : c.a, grown});
  }
  link.tree = sphere_tree(link.spheres);
}

int KinematicTree::link_index(const std::string& name) const {
  for (std::size_t k = 0; k < links.size(); ++k)
    if (links[k].name == name) return int(k);
  return -1;
}

int KinematicTree::joint_index(const std::string& name) const {
  for (std::size_t k = 0; k < joints.size(); ++k)
    if (joints[k].name == name) return int(k);
  return -1;
}

void KinematicTree::apply_mimics(std::vector<double>& values, const MimicRatios& ratios) const {
  // A joint may follow one that follows another (URDF allows it, in any order): each is computed after the
  // joint it follows, at most once; loaders refuse cycles.
  std::vector<char> done(joints.size(), 0);
  const auto compute = [&](auto&& self, std::size_t k, std::size_t depth) -> double {
    const Joint& joint = joints[k];
    if (joint.mimic < 0 || done[k] || depth > joints.size()) return values[k];
    double multiplier = joint.multiplier;
    for (const auto& [index, m] : ratios)
      if (index == int(k)) multiplier = m;
    values[k] = multiplier * self(self, std::size_t(joint.mimic), depth + 1) + joint.offset;
    done[k] = 1;
    return values[k];
  };
  for (std::size_t k = 0; k < joints.size(); ++k) compute(compute, k, 0);
}

std::vector<Pose> KinematicTree::link_poses(const Pose& root, const std::vector<double>& values) const {
  std::vector<Pose> poses;
  link_poses(root, values, poses);
  return poses;
}

void KinematicTree::link_poses(const Pose& root, const std::vector<double>& values,
                               std::vector<Pose>& poses) const {
  poses.assign(links.size(), root);
  for (std::size_t k = 0; k < joints.size(); ++k) place_child(joints[k], values[k], poses);
}

void KinematicTree::chain_poses(const Pose& root, const std::vector<double>& values,
                                const std::vector<int>& chain, std::vector<Pose>& poses) const {
  poses.resize(links.size(), root);
  poses[0] = root;
  for (int k : chain) place_child(joints[k], values[k], poses);
}

std::vector<int> KinematicTree::chain_to(int link) const {
  std::vector<int> chain;
  for (int k = int(joints.size()) - 1; k >= 0; --k)  // parents come before children
    if (joints[k].child == link) {
      chain.push_back(k);
      link = joints[k].parent;
    }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

bool KinematicTree::follows(int k, int joint) const {
  std::size_t steps = 0;
  for (int m = joints[k].mimic; m >= 0 && steps <= joints.size(); m = joints[m].mimic, ++steps)
    if (m == joint) return true;
  return false;
}

std::vector<int> KinematicTree::moved_links(int joint) const {
  std::vector<int> moved;
  for (std::size_t k = joint; k < joints.size(); ++k)  // parents come before children
    if (int(k) == joint || follows(int(k), joint) ||
        std::find(moved.begin(), moved.end(), joints[k].parent) != moved.end())
      moved.push_back(joints[k].child);
  return moved;
}

int KinematicTree::mimic_cycle() const {
  for (std::size_t k = 0; k < joints.size(); ++k) {
    std::size_t steps = 0;
    for (int m = joints[k].mimic; m >= 0; m = joints[m].mimic)
      if (++steps > joints.size()) return int(k);
  }
  return -1;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> KinematicTree::jacobian(const std::vector<Pose>& poses,
                                                                 const std::vector<int>& chain,
                                                                 const Vec3& point) const {
  Eigen::Matrix<double, 6, Eigen::Dynamic> j =
      Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, Eigen::Index(chain.size()));
  for (std::size_t c = 0; c < chain.size(); ++c) {
    const Joint& joint = joints[chain[c]];
    if (joint.type == JointType::fixed) continue;
    // The joint's axis in the world: the child's frame at the joint has the axis's direction whatever the
    // value.
    const Pose& child = poses[joint.child];
    const Vec3 axis = child.linear() * joint.axis;
    if (joint.type == JointType::revolute) {
      j.block<3, 1>(0, Eigen::Index(c)) = axis.cross(point - child.translation());
      j.block<3, 1>(3, Eigen::Index(c)) = axis;
    } else {
      j.block<3, 1>(0, Eigen::Index(c)) = axis;
    }
  }
  return j;
}

geometry::TriangleMesh posed_link_mesh(const Link& link, const Pose& pose) {
  geometry::TriangleMesh mesh;
  if (!link.mesh.empty()) {
    mesh = link.mesh;
  } else {
    for (const Capsule& c : link.capsules) {
      const geometry::TriangleMesh part = geometry::capsule_mesh(c.a, c.b, c.radius);
      const auto base = std::int32_t(mesh.vertices.size());
      mesh.vertices.insert(mesh.vertices.end(), part.vertices.begin(), part.vertices.end());
      for (const geometry::Triangle& t : part.triangles)
        mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
  }
  for (Vec3& p : mesh.vertices) p = pose * p;
  return mesh;
}

std::vector<Sphere> posed_spheres(const KinematicTree& tree, const std::vector<Pose>& link_poses) {
  std::vector<Sphere> out;
  for (std::size_t l = 0; l < tree.links.size(); ++l)
    for (const Sphere& s : tree.links[l].spheres) out.push_back({link_poses[l] * s.center, s.radius});
  return out;
}

}  // namespace graspkit::grasp
