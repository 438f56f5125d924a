#include "hand_loading.h"

#include "../../common/error.h"
#include "detail/description_json.h"
#include "detail/hand_description.h"
#include "urdf_import.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>

#ifndef GRASPKIT_HANDS_SOURCE_DIR
#define GRASPKIT_HANDS_SOURCE_DIR ""
#endif
#ifndef GRASPKIT_HANDS_INSTALL_DIR
#define GRASPKIT_HANDS_INSTALL_DIR ""
#endif

namespace graspkit::grasp {
namespace {

namespace fs = std::filesystem;
using detail::json;

const detail::DescriptionDirectories kHandDirectories{"hand",
                                                      "GRASPKIT_HANDS",
                                                      GRASPKIT_HANDS_SOURCE_DIR,
                                                      GRASPKIT_HANDS_INSTALL_DIR,
                                                      {"gripper3", "barrett", "human"}};

std::vector<std::pair<int, double>> joint_values(const json& j, const HandModel& hand,
                                                 const std::string& where) {
  if (!j.is_object()) throw Error(where + " must map joint names to numbers");
  std::vector<std::pair<int, double>> out;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const int k = hand.joint_index(it.key());
    if (k < 0) throw Error(where + ": no joint named " + it.key());
    out.emplace_back(k, detail::number(it.value(), where + "." + it.key()));
  }
  return out;
}

// The approach frame of a pre-shaped posture that comes fingertips first: at the centroid of the active
// fingers' tips, its z normal to their plane (on the side of the hand's approach z), so that the tips stand
// level over the object and the first of them to touch tells how far the hand came. A fingertip is the
// capsule end of the finger's last link farthest from that link's joint.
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
  if (tips.size() < 3)
    throw Error(file + ": posture " + posture.name + ": a fingertip approach needs three active fingers");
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

// The finger's links by the joint that first moves them out of the palm: a jaw each. A linkage's jaw is
// several branches (a Robotiq's knuckles and fingers): they go together by the way their proxies move as the
// drive closes, with or against the fastest one, once the motion all share is taken out (a Robotiq's pads
// also rise as they close, as much as they move in).
std::vector<std::vector<int>> jaw_branches(const HandModel& hand, const Finger& finger) {
  std::map<int, std::vector<int>> by_joint;
  for (int l : finger.links)
    for (int k : hand.chain_to(l))
      if (k == finger.joint || hand.follows(k, finger.joint)) {
        by_joint[k].push_back(l);
        break;
      }
  std::vector<std::vector<int>> branches;
  for (auto& [k, links] : by_joint) branches.push_back(links);
  if (branches.size() <= 2) return branches;
  std::vector<double> values(hand.joints.size(), 0.0), moved;
  for (std::size_t k = 0; k < values.size(); ++k)
    values[k] = std::clamp(0.0, hand.joints[k].lower, hand.joints[k].upper);
  values[finger.joint] = finger.open;
  hand.apply_mimics(values);
  moved = values;
  moved[finger.joint] += 1e-3 * (finger.closed - finger.open);
  hand.apply_mimics(moved);
  const std::vector<Pose> before = hand.link_poses(Pose::Identity(), values),
                          after = hand.link_poses(Pose::Identity(), moved);
  std::vector<Vec3> velocity;  // of each branch's proxies on average
  Vec3 shared = Vec3::Zero();
  for (const std::vector<int>& branch : branches) {
    Vec3 v = Vec3::Zero();
    int proxies = 0;
    for (int l : branch)
      for (const Sphere& sphere : hand.links[l].spheres)
        v += after[l] * sphere.center - before[l] * sphere.center, ++proxies;
    velocity.push_back(proxies ? Vec3(v / proxies) : v);
    shared += velocity.back() / double(branches.size());
  }
  for (Vec3& v : velocity) v -= shared;
  std::size_t fastest = 0;
  for (std::size_t b = 1; b < velocity.size(); ++b)
    if (velocity[b].norm() > velocity[fastest].norm()) fastest = b;
  std::vector<std::vector<int>> jaws(2);
  for (std::size_t b = 0; b < velocity.size(); ++b) {
    auto& jaw = jaws[velocity[b].dot(velocity[fastest]) >= 0 ? 0 : 1];
    jaw.insert(jaw.end(), branches[b].begin(), branches[b].end());
  }
  return jaws[1].empty() ? branches : jaws;
}

Finger parse_finger(const json& f, const HandModel& hand, const std::string& file) {
  Finger finger;
  finger.name = detail::text(detail::member(f, "name", file + ": a finger"), file + ": a finger's name");
  const std::string what = file + ": finger " + finger.name;
  const std::string joint = detail::text(detail::member(f, "joint", what), what + ".joint");
  finger.joint = hand.joint_index(joint);
  if (finger.joint < 0) throw Error(what + " names an unknown joint " + joint);
  const Joint& drive = hand.joints[finger.joint];
  if (drive.type == JointType::fixed) throw Error(what + ": its joint " + joint + " is fixed");
  // "closing": +1 closes towards the upper limit, -1 towards the lower; "open" and "closed" say where
  // exactly.
  const double closing = detail::number(f, "closing", 1.0, what);
  if (closing != 1 && closing != -1) throw Error(what + ".closing must be 1 or -1");
  finger.open = detail::number(f, "open", closing > 0 ? drive.lower : drive.upper, what);
  finger.closed = detail::number(f, "closed", closing > 0 ? drive.upper : drive.lower, what);
  finger.active = f.value("active", true);
  finger.breakaway = f.value("breakaway", false);
  finger.links = hand.moved_links(finger.joint);
  for (std::size_t k = finger.joint + 1; k < hand.joints.size(); ++k)  // the last moving joint among them
    if (hand.joints[k].type != JointType::fixed &&
        std::find(finger.links.begin(), finger.links.end(), hand.joints[k].child) != finger.links.end())
      finger.tip_joint = int(k);
  if (finger.tip_joint < 0) finger.tip_joint = finger.joint;
  // A tip joint that mimics a joint of its own (the Schunk SVH's last knuckle follows the distal joint)
  // closes with it: breakaway drives that joint. One that mimics the drive (the Barrett's distal joint) is
  // what breakaway decouples.
  for (std::size_t s = 0; hand.joints[finger.tip_joint].mimic >= 0 && s < hand.joints.size(); ++s) {
    const int master = hand.joints[finger.tip_joint].mimic;
    if (master == finger.joint || hand.follows(master, finger.joint)) break;
    finger.tip_joint = master;
  }
  const Joint& tip = hand.joints[finger.tip_joint];
  const double tip_closing = detail::number(f, "tip_closing", 1.0, what);
  if (tip_closing != 1 && tip_closing != -1) throw Error(what + ".tip_closing must be 1 or -1");
  finger.tip_closed = tip_closing > 0 ? tip.upper : tip.lower;
  finger.branches = jaw_branches(hand, finger);
  // The fingertip: the last moved link with collision geometry.
  while (!finger.links.empty() && hand.links[finger.links.back()].spheres.empty()) finger.links.pop_back();
  if (finger.links.empty()) throw Error(what + ": no link it moves has collision geometry (a fingertip)");
  return finger;
}

void parse_gripper3(const json& g, double scale, const std::string& file, Gripper3Geometry& geometry) {
  const std::string what = file + ": gripper3";
  if (!g.is_object()) throw Error(what + " must be an object");
  const auto length = [&](const char* key, double fallback) {
    if (!g.contains(key)) return scale * fallback;
    return scale * detail::positive(g[key], what + "." + key);
  };
  geometry.separation = length("separation", geometry.separation);
  geometry.tip_radius = length("tip_radius", geometry.tip_radius);
  geometry.min_opening = length("min_opening", geometry.min_opening);
  geometry.max_opening = length("max_opening", geometry.max_opening);
  geometry.finger_length = length("finger_length", geometry.finger_length);
  geometry.pregrasp_margin = length("pregrasp_margin", geometry.pregrasp_margin);
  if (!(geometry.min_opening < geometry.max_opening))
    throw Error(what + ": min_opening must be below max_opening");
}

// The reach of a posture's active fingers from its approach origin: for each point of a finger link, its
// distance from the finger's first joint is at most the chain's lengths from that joint to it (the joints
// turn, the lengths stay), so origin-to-joint plus those lengths bounds it in every configuration.
double finger_reach(const HandModel& hand, const Posture& posture) {
  const std::vector<Pose> poses = hand.link_poses(Pose::Identity(), hand.open_configuration(posture));
  double reach = 0;
  for (const Finger& f : hand.fingers) {
    if (!f.active) continue;
    const Joint& drive = hand.joints[f.joint];
    const Vec3 base = (poses[drive.parent] * drive.origin).translation();
    const double to_base = (base - posture.approach.translation()).norm();
    for (int l : f.links) {
      double along = 0;  // the chain's lengths from the drive joint's child down to link l
      for (int k : hand.chain_to(l))
        if (k > f.joint) along += hand.joints[k].origin.translation().norm();
      for (const Sphere& s : hand.links[l].spheres)
        reach = std::max(reach, to_base + along + s.center.norm() + s.radius);
    }
  }
  return reach;
}

}  // namespace

HandModel detail::hand_from_description(const json& j, KinematicTree tree, double scale,
                                        const std::string& file) {
  if (!j.is_object()) throw Error(file + ": a hand description is a JSON object");
  HandModel hand;
  static_cast<KinematicTree&>(hand) = std::move(tree);
  hand.source = file;
  hand.name = detail::text(detail::member(j, "name", file), file + ": name");
  const std::string model = detail::text(j, "contact_model", "closing_fingers", file);
  if (model == "gripper3")
    hand.contact_model = ContactModel::gripper3;
  else if (model != "closing_fingers")
    throw Error(file + ": unknown contact_model \"" + model + "\"");
  if (j.contains("reference_hand_length"))
    hand.length = scale * detail::positive(j["reference_hand_length"], file + ": reference_hand_length");

  const json fingers = j.value("fingers", json::array());
  if (!fingers.is_array()) throw Error(file + ": fingers must be a list");
  for (const json& f : fingers) hand.fingers.push_back(parse_finger(f, hand, file));
  if (hand.fingers.empty()) throw Error(file + ": a hand needs at least one finger (\"fingers\": [...])");

  if (j.contains("approach")) hand.approach = detail::pose(j["approach"], scale, file + ": approach");
  if (j.contains("mount")) hand.mount = detail::pose(j["mount"], scale, file + ": mount");
  const json postures = j.value("postures", json::array());
  if (!postures.is_array()) throw Error(file + ": postures must be a list");
  for (const json& p : postures) {
    Posture posture;
    posture.name =
        detail::text(p, "name", "posture " + std::to_string(hand.postures.size()), file + ": a posture");
    const std::string what = file + ": posture " + posture.name;
    posture.values = joint_values(p.value("values", json::object()), hand, what + ".values");
    posture.multipliers = joint_values(p.value("multipliers", json::object()), hand, what + ".multipliers");
    for (const auto& [k, m] : posture.multipliers)
      if (hand.joints[k].mimic < 0) throw Error(what + " sets the ratio of a joint that mimics none");
    posture.approach = hand.approach;
    if (p.contains("approach")) {
      if (p["approach"] == "fingertips")
        posture.approach = fingertip_approach(hand, posture, file);
      else
        posture.approach = detail::pose(p["approach"], scale, what + " approach");
    }
    hand.postures.push_back(posture);
  }
  if (hand.postures.empty()) hand.postures.push_back({"default", {}, {}, hand.approach});
  const json standoffs = j.value("standoffs", json::array({0.01}));
  if (!standoffs.is_array() || standoffs.empty()) throw Error(file + ": standoffs must be a list of lengths");
  for (const json& s : standoffs) {
    const double standoff = detail::number(s, file + ": a standoff");
    if (standoff < 0) throw Error(file + ": standoffs must not be negative");
    hand.standoffs.push_back(scale * standoff);
  }
  if (j.contains("sampling")) {
    const json& sampling = j["sampling"];
    const std::string what = file + ": sampling";
    if (!sampling.is_object()) throw Error(what + " must be an object");
    const double rotations = detail::number(sampling, "rotations", hand.rotations, what);
    if (rotations < 1 || rotations > 360 || rotations != std::floor(rotations))
      throw Error(what + ".rotations must be a whole number from 1 to 360");
    hand.rotations = int(rotations);
    if (sampling.contains("displacements")) {
      hand.displacements.clear();
      if (!sampling["displacements"].is_array())
        throw Error(what + ".displacements must be a list of numbers");
      for (const json& d : sampling["displacements"])
        hand.displacements.push_back(detail::number(d, what + ".displacements"));
    }
    const double patience = detail::number(sampling, "patience", double(hand.patience), what);
    if (patience < 0 || patience != std::floor(patience))
      throw Error(what + ".patience must be a whole number");
    hand.patience = std::size_t(patience);
  }
  if (j.contains("gripper3")) parse_gripper3(j["gripper3"], scale, file, hand.gripper3);
  hand.pads = j.value("pads", false);
  hand.fingers_must_touch = j.value("fingers_must_touch", true);
  if (hand.contact_model == ContactModel::closing_fingers && hand.fingers.empty())
    throw Error(file + ": a closing_fingers hand needs fingers");
  for (Posture& posture : hand.postures) posture.reach = finger_reach(hand, posture);
  return hand;
}

HandModel load_hand(const std::string& name_or_path, double scale) {
  HandOptions options;
  options.scale = scale;
  return load_hand(name_or_path, options);
}

HandModel load_hand(const std::string& name_or_path, const HandOptions& options) {
  if (!(options.scale > 0) || !std::isfinite(options.scale))
    throw Error("hand scale must be a positive number");
  if (is_urdf(name_or_path)) return load_urdf_hand(name_or_path, options);
  if (!options.config.empty()) throw Error("--hand-config goes with a URDF hand, not " + name_or_path);
  const fs::path file = detail::find_description(name_or_path, kHandDirectories);
  const json j = detail::read_description(file);
  const std::string where = file.string();
  try {
    if (!j.is_object()) throw Error(where + ": a hand description is a JSON object");
    KinematicTree tree =
        detail::parse_tree(detail::member(j, "links", where), j.value("joints", json::array()),
                           file.parent_path(), options.scale, where);
    return detail::hand_from_description(j, std::move(tree), options.scale, where);
  } catch (const json::exception& e) {
    throw Error(where + ": not a valid hand description (" + e.what() + ")");
  }
}

std::vector<std::string> shipped_hands() { return kHandDirectories.shipped; }

}  // namespace graspkit::grasp
