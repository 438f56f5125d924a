#include "hand_model.h"

#include "../common/error.h"
#include "../io/mesh_reader.h"

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#ifndef GRASPKIT_HANDS_SOURCE_DIR
#define GRASPKIT_HANDS_SOURCE_DIR ""
#endif
#ifndef GRASPKIT_HANDS_INSTALL_DIR
#define GRASPKIT_HANDS_INSTALL_DIR ""
#endif

namespace graspkit::grasp {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* const kShippedHands[] = {"gripper3", "barrett", "human"};

fs::path find_hand_file(const std::string& name_or_path) {
  const fs::path given(name_or_path);
  if (given.has_extension() || given.has_parent_path()) return given;
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("GRASPKIT_HANDS")) dirs.emplace_back(env);
  dirs.emplace_back(GRASPKIT_HANDS_SOURCE_DIR);
  dirs.emplace_back(GRASPKIT_HANDS_INSTALL_DIR);
  for (const fs::path& dir : dirs) {
    if (dir.empty()) continue;
    const fs::path file = dir / (name_or_path + ".json");
    if (fs::exists(file)) return file;
  }
  std::string known;
  for (const char* h : kShippedHands) known += std::string(known.empty() ? "" : ", ") + h;
  throw Error("hand \"" + name_or_path + "\": no such file or shipped hand (shipped: " + known + ")");
}

Vec3 vec3(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3) throw Error(what + " must be three numbers");
  Vec3 v(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
  if (!v.allFinite()) throw Error(what + " is not finite");
  return v;
}

Pose pose(const json& j, double scale, const std::string& what) {
  Pose p = Pose::Identity();
  if (j.contains("xyz")) p.translation() = scale * vec3(j["xyz"], what + ".xyz");
  if (j.contains("rpy")) {  // URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)
    const Vec3 rpy = vec3(j["rpy"], what + ".rpy");
    p.linear() = (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
                     .toRotationMatrix();
  }
  return p;
}

// Median split along the longest extent of the centres; returns the node index.
int build_sphere_tree(std::vector<Sphere>& spheres, int begin, int end, std::vector<SphereNode>& tree) {
  Eigen::AlignedBox3d box;
  for (int i = begin; i < end; ++i) box.extend(spheres[i].center);
  const int node = int(tree.size());
  tree.emplace_back();
  Sphere bound{end - begin == 1 ? spheres[begin].center : box.center(), 0.0};
  for (int i = begin; i < end; ++i) bound.radius = std::max(bound.radius, (spheres[i].center - bound.center).norm() + spheres[i].radius);
  tree[node].sphere = bound;
  if (end - begin == 1) return node;
  int axis = 0;
  box.sizes().maxCoeff(&axis);
  const int middle = (begin + end) / 2;
  std::nth_element(spheres.begin() + begin, spheres.begin() + middle, spheres.begin() + end,
                   [axis](const Sphere& a, const Sphere& b) { return a.center[axis] < b.center[axis]; });
  const int left = build_sphere_tree(spheres, begin, middle, tree);
  const int right = build_sphere_tree(spheres, middle, end, tree);
  tree[node].children[0] = left;
  tree[node].children[1] = right;
  return node;
}

// Spheres along the axis, of radius r + b (b = min(0.5 mm, r/4)) and at most 2·√((r + b)² − r²) apart: their
// union contains the capsule and stands out of it by at most b.
void cover_with_spheres(HandLink& link) {
  link.spheres.clear();
  for (const Capsule& c : link.capsules) {
    const double length = (c.b - c.a).norm();
    const double grown = c.radius + std::min(0.0005, 0.25 * c.radius);
    const double longest = 2 * std::sqrt(grown * grown - c.radius * c.radius);
    const int steps = length > 0 ? int(std::ceil(length / longest)) : 0;
    for (int k = 0; k <= steps; ++k)
      link.spheres.push_back({steps ? Vec3(c.a + (double(k) / steps) * (c.b - c.a)) : c.a, grown});
  }
  link.tree.clear();
  if (!link.spheres.empty()) build_sphere_tree(link.spheres, 0, int(link.spheres.size()), link.tree);
}

HandLink parse_link(const json& j, const fs::path& dir, double scale, const std::string& where) {
  HandLink link;
  link.name = j.at("name").get<std::string>();
  for (const json& c : j.value("capsules", json::array())) {
    if (!c.is_array() || c.size() != 7) throw Error(where + ": a capsule is [ax, ay, az, bx, by, bz, radius]");
    Capsule capsule;
    capsule.a = scale * Vec3(c[0].get<double>(), c[1].get<double>(), c[2].get<double>());
    capsule.b = scale * Vec3(c[3].get<double>(), c[4].get<double>(), c[5].get<double>());
    capsule.radius = scale * c[6].get<double>();
    if (!(capsule.radius > 0) || !capsule.a.allFinite() || !capsule.b.allFinite())
      throw Error(where + ": capsule of link " + link.name + " needs finite ends and a positive radius");
    link.capsules.push_back(capsule);
  }
  if (j.contains("mesh")) {
    link.mesh = io::read_mesh((dir / j["mesh"].get<std::string>()).string()).mesh;
    for (Vec3& v : link.mesh.vertices) v *= scale;
  }
  cover_with_spheres(link);
  return link;
}

std::vector<std::pair<int, double>> joint_values(const json& j, const HandModel& hand, const std::string& where) {
  std::vector<std::pair<int, double>> out;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const int k = hand.joint_index(it.key());
    if (k < 0) throw Error(where + ": no joint named " + it.key());
    out.emplace_back(k, it.value().get<double>());
  }
  return out;
}

// A joint's child link, from its parent's pose and the joint's value.
void place_child(const HandJoint& joint, double value, std::vector<Pose>& poses) {
  Pose motion = Pose::Identity();
  if (joint.type == JointType::revolute) motion.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
  else motion.translation() = value * joint.axis;
  poses[joint.child] = poses[joint.parent] * joint.origin * motion;
}

// The approach frame of a pre-shaped posture that comes fingertips first: at the centroid of the active fingers'
// tips, its z normal to their plane (on the side of the hand's approach z), so that the tips stand level over the
// object and the first of them to touch tells how far the hand came. A fingertip is the capsule end of the
// finger's last link farthest from that link's joint.
Pose fingertip_approach(const HandModel& hand, const Posture& posture, const std::string& file) {
  const std::vector<Pose> poses = hand.link_poses(Pose::Identity(), hand.open_configuration(posture));
  std::vector<Vec3> tips;
  for (const Finger& f : hand.fingers) {
    if (!f.active) continue;
    const int link = f.links.back();
    Vec3 tip = Vec3::Zero();
    double reach = -1;
    for (const Capsule& c : hand.links[link].capsules)
      for (const Vec3& end : {c.a, c.b})
        if (end.norm() > reach) reach = end.norm(), tip = end;
    tips.push_back(poses[link] * tip);
  }
  if (tips.size() < 3) throw Error(file + ": posture " + posture.name + ": a fingertip approach needs three active fingers");
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& t : tips) centroid += t;
  centroid /= double(tips.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Vec3& t : tips) scatter += (t - centroid) * (t - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  Vec3 z = solver.eigenvectors().col(0);  // the least spread: the plane's normal
  const Vec3 palm_z = hand.approach.linear().col(2), palm_x = hand.approach.linear().col(0);
  if (z.dot(palm_z) < 0) z = -z;
  const Vec3 x = (palm_x - palm_x.dot(z) * z).normalized();
  Pose frame = Pose::Identity();
  frame.linear() << x, z.cross(x), z;
  frame.translation() = centroid;
  return frame;
}

HandModel parse_hand(const json& j, const fs::path& dir, double scale, const std::string& file) {
  HandModel hand;
  hand.name = j.at("name").get<std::string>();
  const std::string model = j.value("contact_model", "closing_fingers");
  if (model == "gripper3") hand.contact_model = ContactModel::gripper3;
  else if (model != "closing_fingers") throw Error(file + ": unknown contact_model \"" + model + "\"");

  for (const json& l : j.at("links")) hand.links.push_back(parse_link(l, dir, scale, file));
  if (hand.links.empty()) throw Error(file + ": a hand needs links (the first is the palm)");
  std::set<std::string> names;
  for (const HandLink& l : hand.links)
    if (!names.insert(l.name).second) throw Error(file + ": two links named " + l.name);

  std::vector<bool> placed(hand.links.size(), false);
  placed[0] = true;
  for (const json& jj : j.value("joints", json::array())) {
    HandJoint joint;
    joint.name = jj.at("name").get<std::string>();
    joint.parent = hand.link_index(jj.at("parent").get<std::string>());
    joint.child = hand.link_index(jj.at("child").get<std::string>());
    if (joint.parent < 0 || joint.child < 0) throw Error(file + ": joint " + joint.name + " names an unknown link");
    if (!placed[joint.parent] || placed[joint.child])
      throw Error(file + ": joint " + joint.name + " must come after its parent's joint and give its child one parent");
    placed[joint.child] = true;
    joint.origin = pose(jj, scale, file + ": joint " + joint.name);
    joint.axis = vec3(jj.value("axis", json::array({0, 0, 1})), file + ": joint " + joint.name + ".axis");
    if (!(joint.axis.norm() > 0)) throw Error(file + ": joint " + joint.name + " has a zero axis");
    joint.axis.normalize();
    const std::string type = jj.value("type", "revolute");
    if (type == "prismatic") joint.type = JointType::prismatic;
    else if (type != "revolute") throw Error(file + ": joint " + joint.name + ": unknown type " + type);
    const double length_scale = joint.type == JointType::prismatic ? scale : 1.0;
    joint.lower = length_scale * jj.at("lower").get<double>();
    joint.upper = length_scale * jj.at("upper").get<double>();
    if (!(joint.lower <= joint.upper)) throw Error(file + ": joint " + joint.name + " has lower > upper");
    if (jj.contains("mimic")) {
      const json& m = jj["mimic"];
      joint.mimic = hand.joint_index(m.at("joint").get<std::string>());
      if (joint.mimic < 0) throw Error(file + ": joint " + joint.name + " mimics an earlier joint that does not exist");
      joint.multiplier = m.value("multiplier", 1.0);
      joint.offset = length_scale * m.value("offset", 0.0);
    }
    hand.joints.push_back(joint);
  }
  for (std::size_t l = 0; l < placed.size(); ++l)
    if (!placed[l]) throw Error(file + ": link " + hand.links[l].name + " is attached by no joint");

  for (const json& f : j.value("fingers", json::array())) {
    Finger finger;
    finger.name = f.at("name").get<std::string>();
    finger.joint = hand.joint_index(f.at("joint").get<std::string>());
    if (finger.joint < 0) throw Error(file + ": finger " + finger.name + " names an unknown joint");
    const HandJoint& drive = hand.joints[finger.joint];
    finger.open = f.value("open", drive.lower);
    finger.closed = f.value("closed", drive.upper);
    finger.active = f.value("active", true);
    finger.breakaway = f.value("breakaway", false);
    // The links the driving joint moves: its child and every descendant (joints are ordered parents first).
    finger.links.push_back(drive.child);
    for (std::size_t k = finger.joint + 1; k < hand.joints.size(); ++k)
      if (std::find(finger.links.begin(), finger.links.end(), hand.joints[k].parent) != finger.links.end()) {
        finger.links.push_back(hand.joints[k].child);
        finger.tip_joint = int(k);
      }
    if (finger.tip_joint < 0) finger.tip_joint = finger.joint;
    if (hand.links[finger.links.back()].capsules.empty())
      throw Error(file + ": finger " + finger.name + ": its last link needs a capsule (the fingertip)");
    hand.fingers.push_back(finger);
  }

  if (j.contains("approach")) hand.approach = pose(j["approach"], scale, file + ": approach");
  for (const json& p : j.value("postures", json::array())) {
    Posture posture;
    posture.name = p.value("name", "posture " + std::to_string(hand.postures.size()));
    posture.values = joint_values(p.value("values", json::object()), hand, file + ": posture " + posture.name);
    posture.multipliers =
        joint_values(p.value("multipliers", json::object()), hand, file + ": posture " + posture.name);
    for (const auto& [k, m] : posture.multipliers)
      if (hand.joints[k].mimic < 0) throw Error(file + ": posture " + posture.name + " sets the ratio of a joint that mimics none");
    posture.approach = hand.approach;
    if (p.contains("approach")) {
      if (p["approach"] == "fingertips") posture.approach = fingertip_approach(hand, posture, file);
      else posture.approach = pose(p["approach"], scale, file + ": posture " + posture.name + " approach");
    }
    hand.postures.push_back(posture);
  }
  if (hand.postures.empty()) hand.postures.push_back({"default", {}, {}, hand.approach});
  for (const json& s : j.value("standoffs", json::array({0.01}))) hand.standoffs.push_back(scale * s.get<double>());
  if (j.contains("sampling")) {
    const json& sampling = j["sampling"];
    hand.rotations = sampling.value("rotations", hand.rotations);
    if (hand.rotations < 1) throw Error(file + ": sampling.rotations must be at least 1");
    if (sampling.contains("displacements")) hand.displacements = sampling["displacements"].get<std::vector<double>>();
    hand.patience = sampling.value("patience", hand.patience);
  }
  if (j.contains("gripper3")) {
    const json& g = j["gripper3"];
    Gripper3Geometry& geometry = hand.gripper3;
    geometry.separation = scale * g.value("separation", geometry.separation);
    geometry.tip_radius = scale * g.value("tip_radius", geometry.tip_radius);
    geometry.min_opening = scale * g.value("min_opening", geometry.min_opening);
    geometry.max_opening = scale * g.value("max_opening", geometry.max_opening);
    geometry.finger_length = scale * g.value("finger_length", geometry.finger_length);
    geometry.pregrasp_margin = scale * g.value("pregrasp_margin", geometry.pregrasp_margin);
  }
  if (hand.contact_model == ContactModel::closing_fingers && hand.fingers.empty())
    throw Error(file + ": a closing_fingers hand needs fingers");
  return hand;
}

}  // namespace

int HandModel::link_index(const std::string& name) const {
  for (std::size_t k = 0; k < links.size(); ++k)
    if (links[k].name == name) return int(k);
  return -1;
}

int HandModel::joint_index(const std::string& name) const {
  for (std::size_t k = 0; k < joints.size(); ++k)
    if (joints[k].name == name) return int(k);
  return -1;
}

void HandModel::apply_mimics(const Posture& posture, std::vector<double>& values) const {
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const HandJoint& joint = joints[k];
    if (joint.mimic < 0) continue;
    double multiplier = joint.multiplier;
    for (const auto& [index, m] : posture.multipliers)
      if (index == int(k)) multiplier = m;
    values[k] = multiplier * values[joint.mimic] + joint.offset;
  }
}

std::vector<double> HandModel::open_configuration(const Posture& posture) const {
  std::vector<double> values(joints.size(), 0.0);
  for (std::size_t k = 0; k < joints.size(); ++k) values[k] = std::clamp(0.0, joints[k].lower, joints[k].upper);
  for (const Finger& f : fingers) values[f.joint] = f.open;
  for (const auto& [k, v] : posture.values) values[k] = v;
  apply_mimics(posture, values);
  return values;
}

std::vector<Pose> HandModel::link_poses(const Pose& palm, const std::vector<double>& values) const {
  std::vector<Pose> poses;
  link_poses(palm, values, poses);
  return poses;
}

std::vector<int> HandModel::chain_to(int link) const {
  std::vector<int> chain;
  for (int k = int(joints.size()) - 1; k >= 0; --k)  // parents come before children
    if (joints[k].child == link) {
      chain.push_back(k);
      link = joints[k].parent;
    }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

void HandModel::link_poses(const Pose& palm, const std::vector<double>& values, std::vector<Pose>& poses) const {
  poses.assign(links.size(), palm);
  for (std::size_t k = 0; k < joints.size(); ++k) place_child(joints[k], values[k], poses);
}

void HandModel::chain_poses(const Pose& palm, const std::vector<double>& values, const std::vector<int>& chain,
                            std::vector<Pose>& poses) const {
  poses.resize(links.size(), palm);
  poses[0] = palm;
  for (int k : chain) place_child(joints[k], values[k], poses);
}

HandModel load_hand(const std::string& name_or_path, double scale) {
  if (!(scale > 0) || !std::isfinite(scale)) throw Error("hand scale must be a positive number");
  const fs::path file = find_hand_file(name_or_path);
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open for reading");
  try {
    return parse_hand(json::parse(in), file.parent_path(), scale, file.string());
  } catch (const json::exception& e) {
    throw Error(file.string() + ": not a valid hand description (" + e.what() + ")");
  }
}

std::vector<std::string> shipped_hands() { return {std::begin(kShippedHands), std::end(kShippedHands)}; }

geometry::TriangleMesh posed_link_mesh(const HandLink& link, const Pose& pose) {
  geometry::TriangleMesh mesh;
  if (!link.mesh.empty()) {
    mesh = link.mesh;
  } else {
    // Each capsule as a closed mesh: a UV sphere split at its equator and stretched along the axis.
    constexpr int kSegments = 16, kRings = 8;  // kRings per hemisphere
    for (const Capsule& c : link.capsules) {
      const Vec3 axis = (c.b - c.a).norm() > 0 ? Vec3((c.b - c.a).normalized()) : Vec3::UnitZ();
      const Vec3 u = axis.unitOrthogonal(), v = axis.cross(u);
      const auto base = std::int32_t(mesh.vertices.size());
      mesh.vertices.push_back(c.a - c.radius * axis);
      for (int ring = 1; ring <= 2 * kRings; ++ring) {
        const int r = ring <= kRings ? ring : ring - 1;  // the equator ring appears twice: once per cap
        const double polar = M_PI * r / (2 * kRings);
        const Vec3 centre = ring <= kRings ? c.a : c.b;
        for (int s = 0; s < kSegments; ++s) {
          const double azimuth = 2 * M_PI * s / kSegments;
          mesh.vertices.push_back(centre + c.radius * (-std::cos(polar) * axis +
                                                       std::sin(polar) * (std::cos(azimuth) * u + std::sin(azimuth) * v)));
        }
      }
      mesh.vertices.push_back(c.b + c.radius * axis);
      const int rings = 2 * kRings;
      const auto at = [&](int ring, int s) { return base + 1 + (ring - 1) * kSegments + (s % kSegments); };
      const std::int32_t top = std::int32_t(mesh.vertices.size()) - 1;
      for (int s = 0; s < kSegments; ++s) {
        mesh.triangles.push_back({base, at(1, s + 1), at(1, s)});
        mesh.triangles.push_back({top, at(rings, s), at(rings, s + 1)});
        for (int ring = 1; ring < rings; ++ring) {
          mesh.triangles.push_back({at(ring, s), at(ring, s + 1), at(ring + 1, s + 1)});
          mesh.triangles.push_back({at(ring, s), at(ring + 1, s + 1), at(ring + 1, s)});
        }
      }
    }
  }
  for (Vec3& p : mesh.vertices) p = pose * p;
  return mesh;
}

std::vector<Sphere> posed_spheres(const HandModel& hand, const std::vector<Pose>& link_poses) {
  std::vector<Sphere> out;
  for (std::size_t l = 0; l < hand.links.size(); ++l)
    for (const Sphere& s : hand.links[l].spheres) out.push_back({link_poses[l] * s.center, s.radius});
  return out;
}

}  // namespace graspkit::grasp
