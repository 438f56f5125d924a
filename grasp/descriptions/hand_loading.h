// Loading a hand (SPEC §5, §14): a shipped hand by name, a JSON description or a URDF, into a HandModel.
#pragma once

#include "../hands/hand_model.h"

#include <string>
#include <vector>

namespace graspkit::grasp {

struct HandOptions {
  double scale = 1.0;  // multiplies every length of a JSON hand
  std::vector<std::string>
      package_paths;   // where a URDF's package://NAME/... meshes are: DIR/NAME/... or DIR/...
  std::string config;  // a URDF hand's sidecar; empty: FILE.urdf.json beside it, if any
};

/// Reads a hand description. `name_or_path` is a file — JSON, or URDF (`FILE.urdf`, `FILE.urdf#LINK` for the
/// subtree rooted at LINK; urdf_import.h) — or the name of a shipped hand (gripper3, barrett, human) looked
/// up in $GRASPKIT_HANDS, then the source tree, then the installed share/graspkit/hands. `scale` multiplies
/// every length (the human hand's reference length is 0.19 m). Throws graspkit::Error naming the file and the
/// problem.
HandModel load_hand(const std::string& name_or_path, double scale = 1.0);
HandModel load_hand(const std::string& name_or_path, const HandOptions& options);

/// The names of the shipped hands.
std::vector<std::string> shipped_hands();

}  // namespace graspkit::grasp
