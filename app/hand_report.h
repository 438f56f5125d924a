// What `graspkit hand` tells of a hand (SPEC §14): its links, joints, fingers, postures and approach as
// loaded and inferred, as JSON and for people.
#pragma once

#include "mesh_report.h"

#include <graspkit/grasp/hands/hand_model.h>

#include <string>

namespace graspkit::app {

/// The answer of `hand --json`.
json hand_report(const grasp::HandModel& hand);
/// The same, for people: a line per joint, finger and posture.
std::string format_hand_report(const grasp::HandModel& hand);

}  // namespace graspkit::app
