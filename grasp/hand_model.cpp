#include "hand_model.h"

#include "../common/error.h"
#include "detail/description_json.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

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

const detail::DescriptionDirectories kHandDirectories{
    "hand", "GRASPKIT_HANDS", GRASPKIT_HANDS_SOURCE_DIR, GRASPKIT_HANDS_INSTALL_DIR, {"gripper3", "barrett", "human"}};

std::vector<std::pair<int, double>> joint_values(const json& j, const HandModel& hand, const std::string& where) {
  if (!j.is_object()) throw Error(where + " must map joint names to numbers");
  std::vector<std::pair<int, double>> out;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const int k = hand.joint_index(it.key());
    if (k < 0) throw Error(where + ": no joint named " + it.key());
    out.emplace_back(k, detail::number(it.value(), where + "." + it.key()));
  }
  return out;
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

Finger parse_finger(const json& f, const HandModel& hand, const std::string& file) {
  Finger finger;
  finger.name = detail::text(detail::member(f, "name", file + ": a finger"), file + ": a finger's name");
  const std::string what = file + ": finger " + finger.name;
  const std::string joint = detail::text(detail::member(f, "joint", what), what + ".joint");
  finger.joint = hand.joint_index(joint);
  if (finger.joint < 0) throw Error(what + " names an unknown joint " + joint);
  const Joint& drive = hand.joints[finger.joint];
  if (drive.type == JointType::fixed) throw Error(what + ": its joint " + joint + " is fixed");
  finger.open = detail::number(f, "open", drive.lower, what);
  finger.closed = detail::number(f, "closed", drive.upper, what);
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
  if (hand.links[finger.links.back()].capsules.empty()) throw Error(what + ": its last link needs a capsule (the fingertip)");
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
  if (!(geometry.min_opening < geometry.max_opening)) throw Error(what + ": min_opening must be below max_opening");
}

// The reach of a posture's active fingers from its approach origin: for each point of a finger link, its distance
// from the finger's first joint is at most the chain's lengths from that joint to it (the joints turn, the lengths
// stay), so origin-to-joint plus those lengths bounds it in every configuration.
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
      for (const Sphere& s : hand.links[l].spheres) reach = std::max(reach, to_base + along + s.center.norm() + s.radius);
    }
  }
  return reach;
}

HandModel parse_hand(const json& j, const fs::path& dir, double scale, const std::string& file) {
  if (!j.is_object()) throw Error(file + ": a hand description is a JSON object");
  HandModel hand;
  static_cast<KinematicTree&>(hand) = detail::parse_tree(detail::member(j, "links", file), j.value("joints", json::array()),
                                                          dir, scale, file);
  hand.name = detail::text(detail::member(j, "name", file), file + ": name");
  const std::string model = detail::text(j, "contact_model", "closing_fingers", file);
  if (model == "gripper3") hand.contact_model = ContactModel::gripper3;
  else if (model != "closing_fingers") throw Error(file + ": unknown contact_model \"" + model + "\"");
  if (j.contains("reference_hand_length"))
    hand.length = scale * detail::positive(j["reference_hand_length"], file + ": reference_hand_length");

  const json fingers = j.value("fingers", json::array());
  if (!fingers.is_array()) throw Error(file + ": fingers must be a list");
  for (const json& f : fingers) hand.fingers.push_back(parse_finger(f, hand, file));

  if (j.contains("approach")) hand.approach = detail::pose(j["approach"], scale, file + ": approach");
  if (j.contains("mount")) hand.mount = detail::pose(j["mount"], scale, file + ": mount");
  const json postures = j.value("postures", json::array());
  if (!postures.is_array()) throw Error(file + ": postures must be a list");
  for (const json& p : postures) {
    Posture posture;
    posture.name = detail::text(p, "name", "posture " + std::to_string(hand.postures.size()), file + ": a posture");
    const std::string what = file + ": posture " + posture.name;
    posture.values = joint_values(p.value("values", json::object()), hand, what + ".values");
    posture.multipliers = joint_values(p.value("multipliers", json::object()), hand, what + ".multipliers");
    for (const auto& [k, m] : posture.multipliers)
      if (hand.joints[k].mimic < 0) throw Error(what + " sets the ratio of a joint that mimics none");
    posture.approach = hand.approach;
    if (p.contains("approach")) {
      if (p["approach"] == "fingertips") posture.approach = fingertip_approach(hand, posture, file);
      else posture.approach = detail::pose(p["approach"], scale, what + " approach");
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
      if (!sampling["displacements"].is_array()) throw Error(what + ".displacements must be a list of numbers");
      for (const json& d : sampling["displacements"]) hand.displacements.push_back(detail::number(d, what + ".displacements"));
    }
    const double patience = detail::number(sampling, "patience", double(hand.patience), what);
    if (patience < 0 || patience != std::floor(patience)) throw Error(what + ".patience must be a whole number");
    hand.patience = std::size_t(patience);
  }
  if (j.contains("gripper3")) parse_gripper3(j["gripper3"], scale, file, hand.gripper3);
  if (hand.contact_model == ContactModel::closing_fingers && hand.fingers.empty())
    throw Error(file + ": a closing_fingers hand needs fingers");
  for (Posture& posture : hand.postures) posture.reach = finger_reach(hand, posture);
  return hand;
}

}  // namespace

void HandModel::apply_mimics(const Posture& posture, std::vector<double>& values) const {
  KinematicTree::apply_mimics(values, posture.multipliers);
}

std::vector<double> HandModel::open_configuration(const Posture& posture) const {
  std::vector<double> values(joints.size(), 0.0);
  for (std::size_t k = 0; k < joints.size(); ++k) values[k] = std::clamp(0.0, joints[k].lower, joints[k].upper);
  for (const Finger& f : fingers) values[f.joint] = f.open;
  for (const auto& [k, v] : posture.values) values[k] = v;
  apply_mimics(posture, values);
  return values;
}

HandModel load_hand(const std::string& name_or_path, double scale) {
  if (!(scale > 0) || !std::isfinite(scale)) throw Error("hand scale must be a positive number");
  const fs::path file = detail::find_description(name_or_path, kHandDirectories);
  const json description = detail::read_description(file);
  try {
    return parse_hand(description, file.parent_path(), scale, file.string());
  } catch (const json::exception& e) {
    throw Error(file.string() + ": not a valid hand description (" + e.what() + ")");
  }
}

std::vector<std::string> shipped_hands() { return kHandDirectories.shipped; }

}  // namespace graspkit::grasp
