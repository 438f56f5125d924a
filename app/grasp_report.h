// What `plan` and `handover` print and draw of a grasp: its JSON (SPEC §7, §10) and its posed links as scene
// groups.
#pragma once

#include "mesh_report.h"
#include "planning_inputs.h"

#include <graspkit/grasp/planning/grasp_planner.h>
#include <graspkit/grasp/robots/robot_model.h>
#include <graspkit/io/scene_writer.h>

#include <string>
#include <vector>

namespace graspkit::app {

/// A 4×4 pose as rows.
json pose_json(const grasp::Pose& pose);

/// A planned grasp: quality, force closure, hand pose, joints by name, posture, approach, contacts (with
/// finger and link), and `robot` {name, base_pose, flange_pose, arm_joints in chain order} when an arm
/// carries the hand.
json grasp_json(const grasp::HandModel& hand, const grasp::PlannedGrasp& grasp, bool volume,
                const grasp::RobotModel* robot = nullptr);

/// Why candidates were rejected, by filter.
json rejected_json(const grasp::PlanStatistics& statistics);

/// The posed links of a grasp's hand (and of the robot's arm when there is one), each a group
/// `<prefix><link>`.
void append_grasp_groups(const grasp::HandModel& hand, const grasp::PlannedGrasp& grasp,
                         const grasp::RobotModel* robot, const std::string& prefix,
                         const std::array<float, 3>& color, std::vector<io::SceneGroup>& groups);

/// "NAME|FILE[:HAND]": a robot and the hand on its flange (its default hand without one).
/// A grasp as a page lists it: its label, the prefix of its scene groups, ε and contacts.
io::SceneGrasp scene_grasp(const std::string& label, const std::string& prefix, const grasp::PlannedGrasp& g);

grasp::RobotModel load_robot_spec(const std::string& spec, double height,
                                  const DescriptionInput& descriptions);

/// "x,y,z,yaw" as a base pose.
grasp::Pose parse_base(const std::string& text);

}  // namespace graspkit::app
