#include "robot_loading.h"

#include "hand_loading.h"

#include "../../common/error.h"
#include "detail/description_json.h"
#include "urdf_import.h"

#include <algorithm>

#include <cmath>
#include <set>

#ifndef GRASPKIT_ROBOTS_SOURCE_DIR
#define GRASPKIT_ROBOTS_SOURCE_DIR ""
#endif
#ifndef GRASPKIT_ROBOTS_INSTALL_DIR
#define GRASPKIT_ROBOTS_INSTALL_DIR ""
#endif

namespace graspkit::grasp {
namespace {

namespace fs = std::filesystem;
using detail::json;

const detail::DescriptionDirectories kRobotDirectories{"robot",
                                                       "GRASPKIT_ROBOTS",
                                                       GRASPKIT_ROBOTS_SOURCE_DIR,
                                                       GRASPKIT_ROBOTS_INSTALL_DIR,
                                                       {"ur5e", "panda", "human"}};

Pose rot_x(double a) { return Pose(Eigen::AngleAxisd(a, Vec3::UnitX())); }
Pose rot_z(double a) { return Pose(Eigen::AngleAxisd(a, Vec3::UnitZ())); }
Pose trans(const Vec3& v) { return Pose(Eigen::Translation3d(v)); }

struct DhRow {
  double a = 0, d = 0, alpha = 0, theta = 0;  // theta: the joint's zero offset
};

DhRow dh_row(const json& j, double scale, const std::string& what) {
  DhRow r;
  r.a = scale * detail::number(j, "a", 0.0, what);
  r.d = scale * detail::number(j, "d", 0.0, what);
  r.alpha = detail::number(j, "alpha", 0.0, what);
  r.theta = detail::number(j, "theta", 0.0, what);
  return r;
}

// A DH table as a tree whose joints turn about their child's z. Standard DH, F_i = F_{i-1} RotZ(θ_i)
// TransZ(d_i) TransX(a_i) RotX(α_i): RotZ and TransZ commute, so link i's frame is F_{i-1} P_{i-1}
// TransZ(d_i) RotZ(θ_i) with P_i = TransX(a_i) RotX(α_i), and F_i = (link i) · P_i; capsules given in F_i are
// moved into the link's frame. Modified DH, F_i = F_{i-1} RotX(α_i) TransX(a_i) RotZ(θ_i) TransZ(d_i): link
// i's frame is F_i itself. The flange is one more row with θ = 0, fixed.
KinematicTree dh_tree(const json& j, const fs::path& dir, double scale, bool modified,
                      const std::string& file, std::vector<DhRow>& rows) {
  KinematicTree tree;
  tree.links.push_back(detail::parse_link(detail::member(j, "base", file), dir, scale, file));
  const json& chain = detail::member(j, "chain", file);
  if (!chain.is_array() || chain.empty()) throw Error(file + ": chain must be a list of DH rows");
  Pose previous = Pose::Identity();  // P_{i-1} (standard DH)
  std::set<std::string> names{tree.links.front().name};
  const auto add = [&](Link link, const std::string& joint_name, const Pose& origin,
                       const Pose& capsule_frame, JointType type, double lower, double upper) {
    if (!names.insert(link.name).second) throw Error(file + ": two links named " + link.name);
    for (Capsule& c : link.capsules) c.a = capsule_frame * c.a, c.b = capsule_frame * c.b;
    cover_with_spheres(link);
    Joint joint;
    joint.name = joint_name;
    joint.parent = int(tree.links.size()) - 1;
    joint.child = int(tree.links.size());
    joint.origin = origin;
    joint.type = type;
    joint.lower = lower;
    joint.upper = upper;
    tree.links.push_back(std::move(link));
    tree.joints.push_back(joint);
  };
  for (const json& row : chain) {
    const std::string joint =
        detail::text(detail::member(row, "name", file + ": a DH row"), file + ": a DH row's name");
    const std::string what = file + ": joint " + joint;
    const DhRow r = dh_row(row, scale, what);
    rows.push_back(r);
    const double lower = detail::number(detail::member(row, "lower", what), what + ".lower");
    const double upper = detail::number(detail::member(row, "upper", what), what + ".upper");
    if (!(lower <= upper)) throw Error(what + " has lower > upper");
    Link parsed =
        detail::parse_link({{"name", detail::text(detail::member(row, "link", what), what + ".link")},
                            {"capsules", row.value("capsules", json::array())}},
                           dir, scale, file);
    if (modified) {
      add(std::move(parsed), joint, rot_x(r.alpha) * trans(Vec3(r.a, 0, r.d)) * rot_z(r.theta),
          Pose::Identity(), JointType::revolute, lower, upper);
    } else {
      const Pose post = trans(Vec3(r.a, 0, 0)) * rot_x(r.alpha);
      add(std::move(parsed), joint, previous * trans(Vec3(0, 0, r.d)) * rot_z(r.theta), post,
          JointType::revolute, lower, upper);
      previous = post;
    }
  }
  const json& flange = detail::member(j, "flange", file);
  const DhRow r = dh_row(flange, scale, file + ": flange");
  rows.push_back(r);
  Link link;
  link.name = detail::text(detail::member(flange, "name", file + ": flange"), file + ": flange.name");
  const std::string joint = link.name + "_fixed";
  const Pose origin = modified ? rot_x(r.alpha) * trans(Vec3(r.a, 0, r.d))
                               : previous * trans(Vec3(0, 0, r.d)) * trans(Vec3(r.a, 0, 0)) * rot_x(r.alpha);
  add(std::move(link), joint, origin, Pose::Identity(), JointType::fixed, 0, 0);
  return tree;
}

// The DH lengths of a Universal Robots chain, after checking that the table has its shape (standard DH, six
// rows, α = (π/2, 0, 0, π/2, −π/2, 0), a1 = a4 = a5 = a6 = 0, d2 = d3 = 0, no θ offsets, the flange at frame
// 6).
std::vector<double> ur_lengths(const std::vector<DhRow>& rows, bool standard, const std::string& file) {
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  bool shaped = standard && rows.size() == 7;
  for (std::size_t i = 0; shaped && i < 6; ++i)
    shaped = std::abs(rows[i].alpha - alpha[i]) < 1e-12 && rows[i].theta == 0 &&
             (i == 1 || i == 2 || rows[i].a == 0) && (!(i == 1 || i == 2) || rows[i].d == 0);
  shaped = shaped && rows[6].a == 0 && rows[6].d == 0 && rows[6].alpha == 0 && rows[6].theta == 0;
  if (!shaped)
    throw Error(file +
                ": \"ik\": \"ur\" needs a Universal Robots DH table (standard, alpha = pi/2, 0, 0, pi/2, "
                "-pi/2, 0; a1 = a4 = a5 = a6 = 0; d2 = d3 = 0; the flange at frame 6)");
  return {rows[0].d, rows[1].a, rows[2].a, rows[3].d, rows[4].d, rows[5].d};
}

RobotModel parse_robot(const json& j, const fs::path& dir, const RobotOptions& options,
                       const std::string& file) {
  if (!j.is_object()) throw Error(file + ": a robot description is a JSON object");
  RobotModel robot;
  robot.name = detail::text(detail::member(j, "name", file), file + ": name");
  double scale = 1;
  if (j.contains("body_height")) {
    const double reference = detail::positive(j["body_height"], file + ": body_height");
    if (options.height != 0) {
      if (!(options.height > 0) || !std::isfinite(options.height))
        throw Error("body height must be a positive number");
      scale = options.height / reference;
    }
  } else if (options.height != 0) {
    throw Error(file + ": robot " + robot.name + " does not scale with a body height");
  }

  const std::string dh = detail::text(j, "dh", "", file);
  const std::string ik = detail::text(j, "ik", "numeric", file);
  if (ik != "numeric" && ik != "ur") throw Error(file + ": ik must be \"numeric\" or \"ur\"");
  if (dh == "standard" || dh == "modified") {
    std::vector<DhRow> rows;  // the chain's, then the flange's
    robot.arm = dh_tree(j, dir, scale, dh == "modified", file, rows);
    robot.flange = int(robot.arm.links.size()) - 1;
    if (ik == "ur") robot.ur_lengths = ur_lengths(rows, dh == "standard", file);
  } else if (dh.empty()) {
    robot.arm = detail::parse_tree(detail::member(j, "links", file), detail::member(j, "joints", file), dir,
                                   scale, file);
    const std::string flange = detail::text(
        detail::member(detail::member(j, "flange", file), "name", file + ": flange"), file + ": flange.name");
    robot.flange = robot.arm.link_index(flange);
    if (robot.flange < 0) throw Error(file + ": the flange " + flange + " is not a link");
  } else {
    throw Error(file + ": dh must be \"standard\" or \"modified\"");
  }
  if (ik == "ur" && robot.ur_lengths.empty())
    throw Error(file + ": the closed-form \"ur\" inverse kinematics needs a DH table");
  detail::complete_robot(robot, j, options, scale, file);
  return robot;
}

}  // namespace

void detail::complete_robot(RobotModel& robot, const json& j, const RobotOptions& options, double scale,
                            const std::string& file) {
  robot.chain = robot.arm.chain_to(robot.flange);
  for (int k : robot.chain) {
    const Joint& joint = robot.arm.joints[k];
    if (joint.type != JointType::fixed && joint.mimic < 0) robot.variables.push_back(k);
    robot.reach +=
        joint.origin.translation().norm() +
        (joint.type == JointType::prismatic ? std::max(std::abs(joint.lower), std::abs(joint.upper)) : 0.0);
  }
  if (robot.variables.empty()) throw Error(file + ": the arm has no joint between its base and its flange");

  json rest = j.value("rest", json());
  if (rest.is_null() &&
      j.value("rest_optional", false))  // a URDF's arm: at its zero posture, within the limits
    for (int k : robot.variables)
      rest.push_back(std::clamp(0.0, robot.arm.joints[k].lower, robot.arm.joints[k].upper));
  if (!rest.is_array() || rest.size() != robot.variables.size())
    throw Error(file + ": rest must give one value per arm joint (" + std::to_string(robot.variables.size()) +
                ")");
  for (std::size_t v = 0; v < robot.variables.size(); ++v) {
    const Joint& joint = robot.arm.joints[robot.variables[v]];
    const double value = detail::number(rest[v], file + ": rest");
    if (value < joint.lower || value > joint.upper)
      throw Error(file + ": the rest value of " + joint.name + " is beyond its limits");
    robot.rest.push_back(value);
  }

  // The hand: the default one, or the caller's; a person's hand scales with the arm's body height.
  const std::string hand =
      options.hand.empty() ? detail::text(detail::member(j, "default_hand", file), file + ": default_hand")
                           : options.hand;
  double hand_scale = options.hand_scale > 0 ? options.hand_scale : 1.0;
  HandOptions hand_options;
  hand_options.scale = hand_scale;
  hand_options.package_paths = options.package_paths;
  hand_options.config = options.hand_config;
  robot.hand = load_hand(hand, hand_options);
  if (options.hand_scale == 0 && j.contains("hand_length") && robot.hand.length > 0) {
    hand_scale = scale * detail::positive(j["hand_length"], file + ": hand_length") / robot.hand.length;
    hand_options.scale = hand_scale;
    if (std::abs(hand_scale - 1) > 1e-12) robot.hand = load_hand(hand, hand_options);
  }
  for (const Link& l : robot.hand.links)
    if (robot.arm.link_index(l.name) >= 0)
      throw Error(file + ": the hand's link " + l.name + " has the name of one of the arm's links");
  Pose adapter = Pose::Identity();  // between the flange and the hand's mount frame
  if (j.contains("mounts") && !j["mounts"].is_object())
    throw Error(file + ": mounts must map hand names to poses");
  if (j.contains("mounts") && j["mounts"].contains(robot.hand.name))
    adapter = detail::pose(j["mounts"][robot.hand.name], scale, file + ": mounts." + robot.hand.name);
  robot.mount = adapter * robot.hand.mount.inverse();

  if (j.contains("placement")) {
    const json& p = j["placement"];
    robot.placement_distance =
        scale * detail::number(p, "distance", robot.placement_distance, file + ": placement");
    robot.placement_height =
        scale * detail::number(p, "height", robot.placement_height, file + ": placement");
  }
}

RobotModel load_robot(const std::string& name_or_path, const RobotOptions& options) {
  if (is_urdf(name_or_path)) return load_urdf_robot(name_or_path, options);
  const fs::path file = detail::find_description(name_or_path, kRobotDirectories);
  const json description = detail::read_description(file);
  try {
    return parse_robot(description, file.parent_path(), options, file.string());
  } catch (const json::exception& e) {
    throw Error(file.string() + ": not a valid robot description (" + e.what() + ")");
  }
}

std::vector<std::string> shipped_robots() { return kRobotDirectories.shipped; }

}  // namespace graspkit::grasp
