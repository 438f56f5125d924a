#include "hand_report.h"

#include "grasp_report.h"

#include <sstream>

namespace graspkit::app {
namespace {

const char* type_name(const grasp::Joint& j) {
  switch (j.type) {
    case grasp::JointType::prismatic:
      return "prismatic";
    case grasp::JointType::fixed:
      return "fixed";
    default:
      return j.continuous ? "continuous" : "revolute";
  }
}

std::size_t collision_spheres(const grasp::HandModel& hand) {
  std::size_t proxies = 0;
  for (const grasp::Link& l : hand.links) proxies += l.spheres.size();
  return proxies;
}

// The widest distance between two fingertips (the centres of the last links' proxies; a jaw's branches each
// have one) with every finger open, over the postures: what the hand can enclose across (a three-fingertip
// gripper: its widest opening). A scale for "does this object fit", not a guarantee.
double span(const grasp::HandModel& hand) {
  if (hand.contact_model == grasp::ContactModel::gripper3) return hand.gripper3.max_opening;
  double widest = 0;
  for (const grasp::Posture& posture : hand.postures) {
    const std::vector<grasp::Pose> poses =
        hand.link_poses(grasp::Pose::Identity(), hand.open_configuration(posture));
    std::vector<geometry::Vec3> tips;
    for (const grasp::Finger& f : hand.fingers)
      for (const std::vector<int>& branch :
           f.branches.empty() ? std::vector<std::vector<int>>{f.links} : f.branches)
        for (auto l = branch.rbegin(); l != branch.rend(); ++l) {
          const std::vector<grasp::Sphere>& spheres = hand.links[*l].spheres;
          if (spheres.empty()) continue;
          geometry::Vec3 centre = geometry::Vec3::Zero();
          for (const grasp::Sphere& s : spheres) centre += poses[*l] * s.center / double(spheres.size());
          tips.push_back(centre);
          break;
        }
    for (std::size_t i = 0; i < tips.size(); ++i)
      for (std::size_t j = i + 1; j < tips.size(); ++j) widest = std::max(widest, (tips[i] - tips[j]).norm());
  }
  return widest;
}

// The narrowest opening between opposing fingertips: a three-fingertip gripper's smallest; 0 for a hand whose
// fingers close onto each other.
double narrowest(const grasp::HandModel& hand) {
  return hand.contact_model == grasp::ContactModel::gripper3 ? hand.gripper3.min_opening : 0.0;
}

}  // namespace

// What `hand --json` prints: links, joints, fingers, postures and the approach as loaded and inferred.
json hand_report(const grasp::HandModel& hand) {
  json links = json::array(), joints = json::array(), fingers = json::array(), postures = json::array();
  for (const grasp::Link& l : hand.links) links.push_back(l.name);
  for (const grasp::Joint& j : hand.joints) {
    json mimic = nullptr;
    if (j.mimic >= 0)
      mimic = {{"joint", hand.joints[j.mimic].name}, {"multiplier", j.multiplier}, {"offset", j.offset}};
    joints.push_back({{"name", j.name},
                      {"type", type_name(j)},
                      {"parent", hand.links[j.parent].name},
                      {"child", hand.links[j.child].name},
                      {"lower", j.lower},
                      {"upper", j.upper},
                      {"mimic", mimic}});
  }
  for (const grasp::Finger& f : hand.fingers) {
    json moved = json::array();
    for (int l : f.links) moved.push_back(hand.links[l].name);
    fingers.push_back({{"name", f.name},
                       {"joint", hand.joints[f.joint].name},
                       {"closing", f.closed >= f.open ? 1 : -1},
                       {"open", f.open},
                       {"closed", f.closed},
                       {"links", moved},
                       {"jaws", f.branches.size()},
                       {"breakaway", f.breakaway},
                       {"active", f.active}});
  }
  for (const grasp::Posture& p : hand.postures) {
    json values = json::object();
    for (const auto& [k, v] : p.values) values[hand.joints[k].name] = v;
    postures.push_back({{"name", p.name}, {"values", values}, {"approach", pose_json(p.approach)}});
  }
  const std::size_t proxies = collision_spheres(hand);
  json out = {{"name", hand.name},
              {"source", hand.source},
              {"sidecar", hand.sidecar.empty() ? json(nullptr) : json(hand.sidecar)},
              {"palm", hand.links.front().name},
              {"links", links},
              {"joints", joints},
              {"fingers", fingers},
              {"approach", pose_json(hand.approach)},
              {"mount", pose_json(hand.mount)},
              {"postures", postures},
              {"standoffs", hand.standoffs},
              {"pads", hand.pads},
              {"span", span(hand)},
              {"narrowest", narrowest(hand)},
              {"collision_spheres", proxies}};
  if (!hand.warnings.empty()) out["warnings"] = hand.warnings;
  return out;
}

// The same, for people.
std::string format_hand_report(const grasp::HandModel& hand) {
  const std::size_t proxies = collision_spheres(hand);
  std::ostringstream text;
  text << hand.name << " (" << hand.source << (hand.sidecar.empty() ? "" : ", sidecar " + hand.sidecar)
       << ")\n"
       << "  palm " << hand.links.front().name << ", " << hand.links.size() << " links, "
       << hand.joints.size() << " joints, " << proxies << " collision spheres" << (hand.pads ? ", pads" : "")
       << "\n";
  for (const grasp::Joint& j : hand.joints) {
    if (j.type == grasp::JointType::fixed) continue;
    text << "  joint " << j.name << ": " << type_name(j) << " [" << j.lower << ", " << j.upper << "]";
    if (j.mimic >= 0)
      text << " = " << j.multiplier << " * " << hand.joints[j.mimic].name << " + " << j.offset;
    text << "\n";
  }
  for (const grasp::Finger& f : hand.fingers)
    text << "  finger " << f.name << ": driven by " << hand.joints[f.joint].name << ", closing "
         << (f.closed >= f.open ? "+" : "-") << " from " << f.open << " to " << f.closed << ", "
         << f.links.size() << " links"
         << (f.branches.size() > 1 ? ", " + std::to_string(f.branches.size()) + " jaws" : "")
         << (f.breakaway ? ", breakaway" : "") << "\n";
  for (const grasp::Posture& p : hand.postures) text << "  posture " << p.name << "\n";
  for (const std::string& w : hand.warnings) text << "  warning: " << w << "\n";
  return text.str();
}

}  // namespace graspkit::app
