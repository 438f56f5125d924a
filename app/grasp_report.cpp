#include "grasp_report.h"

#include <graspkit/common/error.h>
#include <graspkit/grasp/descriptions/robot_loading.h>

#include <cmath>
#include <sstream>

namespace graspkit::app {

json pose_json(const grasp::Pose& pose) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({pose(r, 0), pose(r, 1), pose(r, 2), pose(r, 3)});
  return rows;
}

json grasp_json(const grasp::HandModel& hand, const grasp::PlannedGrasp& g, bool volume,
                const grasp::RobotModel* robot) {
  json joints = json::object();
  for (std::size_t k = 0; k < hand.joints.size(); ++k)
    if (hand.joints[k].type != grasp::JointType::fixed) joints[hand.joints[k].name] = g.joints[k];
  json contacts = json::array();
  for (const grasp::FingerContact& c : g.contacts) {
    json contact = {{"position", json_vector(c.contact.position)},
                    {"normal", json_vector(c.contact.normal)},
                    {"finger", hand.fingers[c.finger].name},
                    {"model", c.contact.soft() ? "soft" : "hard"}};
    if (c.contact.soft()) contact["torsion"] = c.contact.torsion;
    if (c.link >= 0) contact["link"] = hand.links[c.link].name;
    contacts.push_back(contact);
  }
  json out = {{"quality", g.quality.epsilon},
              {"force_closure", g.quality.force_closure},
              {"hand_pose", pose_json(g.hand_pose)},
              {"joints", joints},
              {"posture", g.posture},
              {"approach", json_vector(g.approach)},
              {"contacts", contacts}};
  if (volume) out["volume"] = g.quality.volume;
  if (robot && g.arm) {
    json arm = json::object();
    for (std::size_t v = 0; v < robot->variables.size(); ++v)
      arm[robot->arm.joints[robot->variables[v]].name] = g.arm->joints[v];
    out["robot"] = {{"name", robot->name},
                    {"hand", robot->hand.name},
                    {"base_pose", pose_json(robot->base)},
                    {"flange_pose", pose_json(g.arm->flange)},
                    {"flange", robot->arm.links[robot->flange].name},
                    {"arm_joints", arm}};
  }
  return out;
}

json rejected_json(const grasp::PlanStatistics& s) {
  return {{"kinematics", s.kinematic_rejects},
          {"collision", s.collision_rejects},
          {"off_target", s.off_target},
          {"unreachable", s.unreachable},
          {"not_force_closure", s.not_force_closure},
          {"bounded_below_best", s.pruned},
          {"physics", s.filtered}};
}

void append_grasp_groups(const grasp::HandModel& hand, const grasp::PlannedGrasp& g,
                         const grasp::RobotModel* robot, const std::string& prefix,
                         const std::array<float, 3>& color, std::vector<io::SceneGroup>& groups) {
  const auto poses = hand.link_poses(g.hand_pose, g.joints);
  // A link with a mesh keeps it as the shape its group moves (a page then stores it once for every grasp).
  const auto link_group = [&](const grasp::Link& link, const grasp::Pose& pose,
                              const std::array<float, 3>& c) {
    io::SceneGroup group{prefix + link.name, grasp::posed_link_mesh(link, pose), c};
    if (!link.mesh.empty()) group.shape = &link.mesh, group.pose = pose;
    groups.push_back(std::move(group));
  };
  for (std::size_t l = 0; l < hand.links.size(); ++l) link_group(hand.links[l], poses[l], color);
  if (!robot || !g.arm) return;
  const auto arm = robot->link_poses(g.arm->joints);
  for (std::size_t l = 0; l < robot->arm.links.size(); ++l)
    if (!robot->arm.links[l].capsules.empty() || !robot->arm.links[l].mesh.empty())
      link_group(robot->arm.links[l], arm[l],
                 {0.6f * color[0] + 0.2f, 0.6f * color[1] + 0.2f, 0.6f * color[2] + 0.2f});
}

io::SceneGrasp scene_grasp(const std::string& label, const std::string& prefix,
                           const grasp::PlannedGrasp& g) {
  io::SceneGrasp out{label, prefix, g.quality.epsilon, {}};
  for (const grasp::FingerContact& c : g.contacts)
    out.contacts.push_back({c.contact.position, c.contact.normal});
  return out;
}

grasp::RobotModel load_robot_spec(const std::string& spec, double height,
                                  const DescriptionInput& descriptions) {
  grasp::RobotOptions options;
  options.height = height;
  options.package_paths = descriptions.package_paths;
  options.hand_config = descriptions.hand_config;
  std::string robot = spec;
  const std::size_t colon = spec.rfind(':');
  if (colon != std::string::npos) {
    robot = spec.substr(0, colon);
    options.hand = spec.substr(colon + 1);
    if (robot.empty() || options.hand.empty()) throw Error("robot \"" + spec + "\": write NAME or NAME:HAND");
  }
  return grasp::load_robot(robot, options);
}

grasp::Pose parse_base(const std::string& text) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v))
      throw Error("base \"" + text + "\": not four numbers x,y,z,yaw");
    values.push_back(v);
  }
  if (values.size() != 4) throw Error("base \"" + text + "\": give x,y,z,yaw (metres, radians)");
  return grasp::base_pose(values[0], values[1], values[2], values[3]);
}

}  // namespace graspkit::app
