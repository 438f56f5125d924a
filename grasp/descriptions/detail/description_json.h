// Reading hand and robot description files (JSON): what both kinds share — finding a shipped file, numbers
// checked for type and range, poses, links and joints. Every error names the file and the entry.
#pragma once

#include "../../kinematics/kinematic_tree.h"
#include "../robot_loading.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace graspkit::grasp::detail {

using nlohmann::json;

/// Where shipped descriptions of one kind live: an environment variable, the source tree, the installed tree.
struct DescriptionDirectories {
  const char* kind;         // "hand", "robot"
  const char* environment;  // e.g. GRASPKIT_HANDS
  const char* source;
  const char* installed;
  std::vector<std::string> shipped;
};

/// `name_or_path` itself when it names a file (it has an extension or a directory), else `<name>.json` in the
/// directories, in that order. Throws graspkit::Error listing the shipped names.
std::filesystem::path find_description(const std::string& name_or_path,
                                       const DescriptionDirectories& directories);

/// The parsed file; throws graspkit::Error naming it when it cannot be read or is not JSON.
json read_description(const std::filesystem::path& file);

/// A finite number (throws naming `what` otherwise).
double number(const json& j, const std::string& what);
/// j[key] as a finite number, or `fallback` when absent (j must be an object).
double number(const json& j, const char* key, double fallback, const std::string& what);
/// A positive finite number.
double positive(const json& j, const std::string& what);
/// A string.
std::string text(const json& j, const std::string& what);
/// j[key] as a string, or `fallback` when absent (j must be an object).
std::string text(const json& j, const char* key, const std::string& fallback, const std::string& what);
/// An object or array member that must be there.
const json& member(const json& j, const char* key, const std::string& what);

Vec3 vec3(const json& j, const std::string& what);
/// {"xyz": [...], "rpy": [...]} (URDF's convention: R = Rz(yaw) Ry(pitch) Rx(roll)), lengths times `scale`.
Pose pose(const json& j, double scale, const std::string& what);

/// Links ([{"name", "capsules": [[ax, ay, az, bx, by, bz, r], ...], "mesh": file}]) and joints ([{"name",
/// "parent", "child", "type": revolute|prismatic|fixed, "xyz", "rpy", "axis", "lower", "upper", "mimic":
/// {"joint", "multiplier", "offset"}}], parents first) as a tree; meshes relative to `dir`, lengths times
/// `scale`. `where` names the file in errors.
KinematicTree parse_tree(const json& links, const json& joints, const std::filesystem::path& dir,
                         double scale, const std::string& where);
/// One link (its spheres made); appended to `tree.links` by parse_tree.
Link parse_link(const json& j, const std::filesystem::path& dir, double scale, const std::string& where);
/// One joint of `tree`, whose links exist; appended by the caller after its checks.
Joint parse_joint(const json& j, const KinematicTree& tree, double scale, const std::string& where);

/// The rest of a robot once its arm and flange are set: the chain, its variables and reach, the rest posture
/// (j["rest"]; the arm's zero posture clamped to the limits when absent and j["rest_optional"]), the hand
/// (options.hand, else j["default_hand"]) mounted by j["mounts"], the placement. `scale` is the body
/// height's.
void complete_robot(RobotModel& robot, const json& j, const RobotOptions& options, double scale,
                    const std::string& file);

}  // namespace graspkit::grasp::detail
