// The part of a hand description that is not its kinematic tree (fingers, postures, approach, sampling): read
// from a JSON hand file after its links and joints, and from what a URDF import infers and its sidecar
// overrides.
#pragma once

#include "../../hands/hand_model.h"

#include <nlohmann/json.hpp>

#include <string>

namespace graspkit::grasp::detail {

/// The hand `tree` makes with the fingers, postures, approach, mount, standoffs, sampling and contact model
/// of `description` (lengths in it times `scale`). Throws graspkit::Error naming `file`.
HandModel hand_from_description(const nlohmann::json& description, KinematicTree tree, double scale,
                                const std::string& file);

}  // namespace graspkit::grasp::detail
