#include "description_json.h"

#include "../../../common/error.h"
#include "../../../io/mesh_reader.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>

namespace graspkit::grasp::detail {

namespace fs = std::filesystem;

fs::path find_description(const std::string& name_or_path, const DescriptionDirectories& directories) {
  const fs::path given(name_or_path);
  if (given.has_extension() || given.has_parent_path()) return given;
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv(directories.environment)) dirs.emplace_back(env);
  dirs.emplace_back(directories.source);
  dirs.emplace_back(directories.installed);
  for (const fs::path& dir : dirs) {
    if (dir.empty()) continue;
    const fs::path file = dir / (name_or_path + ".json");
    if (fs::exists(file)) return file;
  }
  std::string known;
  for (const std::string& name : directories.shipped) known += (known.empty() ? "" : ", ") + name;
  throw Error(std::string(directories.kind) + " \"" + name_or_path + "\": no such file or shipped " +
              directories.kind + " (shipped: " + known + ")");
}

json read_description(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open for reading");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw Error(file.string() + ": not JSON (" + e.what() + ")");
  }
}

double number(const json& j, const std::string& what) {
  if (!j.is_number()) throw Error(what + " must be a number");
  const double value = j.get<double>();
  if (!std::isfinite(value)) throw Error(what + " is not finite");
  return value;
}

double number(const json& j, const char* key, double fallback, const std::string& what) {
  if (!j.is_object()) throw Error(what + " must be an object");
  if (!j.contains(key)) return fallback;
  return number(j[key], what + "." + key);
}

double positive(const json& j, const std::string& what) {
  const double value = number(j, what);
  if (!(value > 0)) throw Error(what + " must be positive");
  return value;
}

std::string text(const json& j, const std::string& what) {
  if (!j.is_string()) throw Error(what + " must be a string");
  return j.get<std::string>();
}

std::string text(const json& j, const char* key, const std::string& fallback, const std::string& what) {
  if (!j.is_object()) throw Error(what + " must be an object");
  if (!j.contains(key)) return fallback;
  return text(j[key], what + "." + key);
}

const json& member(const json& j, const char* key, const std::string& what) {
  if (!j.is_object()) throw Error(what + " must be an object");
  if (!j.contains(key)) throw Error(what + " has no \"" + key + "\"");
  return j[key];
}

Vec3 vec3(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3) throw Error(what + " must be three numbers");
  return Vec3(number(j[0], what), number(j[1], what), number(j[2], what));
}

Pose pose(const json& j, double scale, const std::string& what) {
  if (!j.is_object()) throw Error(what + " must be an object with xyz and rpy");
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

Link parse_link(const json& j, const fs::path& dir, double scale, const std::string& where) {
  Link link;
  link.name = text(member(j, "name", where + ": a link"), where + ": a link's name");
  const std::string what = where + ": link " + link.name;
  const json capsules = j.value("capsules", json::array());
  if (!capsules.is_array()) throw Error(what + ": capsules must be a list");
  for (const json& c : capsules) {
    if (!c.is_array() || c.size() != 7) throw Error(what + ": a capsule is [ax, ay, az, bx, by, bz, radius]");
    Capsule capsule;
    capsule.a = scale * Vec3(number(c[0], what), number(c[1], what), number(c[2], what));
    capsule.b = scale * Vec3(number(c[3], what), number(c[4], what), number(c[5], what));
    capsule.radius = scale * positive(c[6], what + ": a capsule's radius");
    link.capsules.push_back(capsule);
  }
  if (j.contains("mesh")) {
    link.mesh = io::read_mesh((dir / text(j["mesh"], what + ".mesh")).string()).mesh;
    for (Vec3& v : link.mesh.vertices) v *= scale;
  }
  cover_with_spheres(link);
  return link;
}

Joint parse_joint(const json& j, const KinematicTree& tree, double scale, const std::string& where) {
  Joint joint;
  joint.name = text(member(j, "name", where + ": a joint"), where + ": a joint's name");
  const std::string what = where + ": joint " + joint.name;
  const std::string parent = text(member(j, "parent", what), what + ".parent");
  const std::string child = text(member(j, "child", what), what + ".child");
  joint.parent = tree.link_index(parent);
  joint.child = tree.link_index(child);
  if (joint.parent < 0) throw Error(what + " names an unknown parent link " + parent);
  if (joint.child < 0) throw Error(what + " names an unknown child link " + child);
  joint.origin = pose(j, scale, what);
  joint.axis = vec3(j.value("axis", json::array({0, 0, 1})), what + ".axis");
  if (!(joint.axis.norm() > 0)) throw Error(what + " has a zero axis");
  joint.axis.normalize();
  const std::string type = text(j, "type", "revolute", what);
  if (type == "prismatic")
    joint.type = JointType::prismatic;
  else if (type == "fixed")
    joint.type = JointType::fixed;
  else if (type != "revolute")
    throw Error(what + ": unknown type " + type);
  if (joint.type == JointType::fixed) return joint;
  const double length_scale = joint.type == JointType::prismatic ? scale : 1.0;
  joint.lower = length_scale * number(member(j, "lower", what), what + ".lower");
  joint.upper = length_scale * number(member(j, "upper", what), what + ".upper");
  if (!(joint.lower <= joint.upper)) throw Error(what + " has lower > upper");
  joint.effort = number(j, "effort", 0.0, what);
  if (!(joint.effort >= 0) || !std::isfinite(joint.effort))
    throw Error(what + ".effort must be a force or torque >= 0");
  if (j.contains("mimic")) {
    const json& m = j["mimic"];
    const std::string followed = text(member(m, "joint", what + ".mimic"), what + ".mimic.joint");
    joint.mimic = tree.joint_index(followed);
    if (joint.mimic < 0) throw Error(what + " mimics " + followed + ", which is not an earlier joint");
    joint.multiplier = number(m, "multiplier", 1.0, what + ".mimic");
    joint.offset = length_scale * number(m, "offset", 0.0, what + ".mimic");
  }
  return joint;
}

KinematicTree parse_tree(const json& links, const json& joints, const fs::path& dir, double scale,
                         const std::string& where) {
  if (!links.is_array() || links.empty())
    throw Error(where + ": \"links\" must be a list of links (the first is the root)");
  if (!joints.is_array()) throw Error(where + ": \"joints\" must be a list");
  KinematicTree tree;
  std::set<std::string> names;
  for (const json& l : links) {
    tree.links.push_back(parse_link(l, dir, scale, where));
    if (!names.insert(tree.links.back().name).second)
      throw Error(where + ": two links named " + tree.links.back().name);
  }
  std::vector<bool> placed(tree.links.size(), false);
  placed[0] = true;
  for (const json& j : joints) {
    Joint joint = parse_joint(j, tree, scale, where);
    if (tree.joint_index(joint.name) >= 0) throw Error(where + ": two joints named " + joint.name);
    if (!placed[joint.parent] || placed[joint.child])
      throw Error(where + ": joint " + joint.name +
                  " must come after its parent's joint and give its child one parent");
    placed[joint.child] = true;
    tree.joints.push_back(joint);
  }
  for (std::size_t l = 0; l < placed.size(); ++l)
    if (!placed[l]) throw Error(where + ": link " + tree.links[l].name + " is attached by no joint");
  return tree;
}

}  // namespace graspkit::grasp::detail
