// A plan's grasps as a data set (SPEC §11): the ACRONYM layout in HDF5 — grasps/transforms (N, 4, 4) palm
// poses in the object's frame, grasps/qualities/epsilon (N), grasps/qualities/physics_held (N, when the plan
// tested its grasps), grasps/joints (N, J) with the joint names as an attribute, object/file, object/scale.
#pragma once

#include <string>

namespace graspkit::app {

/// Writes the grasps of `plan_file` (the JSON of plan --json or of a batch output) into `h5_file`. Throws
/// graspkit::Error naming the file.
void export_h5(const std::string& plan_file, const std::string& h5_file);

}  // namespace graspkit::app
