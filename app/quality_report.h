// What `graspkit quality` answers for a contact set (SPEC §7): status, force closure, ε and the wrench hull's
// volume, each with the time it took.
#pragma once

#include "mesh_report.h"

#include <graspkit/grasp/wrench/contact_sets.h>
#include <graspkit/grasp/wrench/wrench_space.h>

namespace graspkit::app {

/// `status`, `force_closure`, `epsilon` and `time_us` from only as much of the hull as decides the origin
/// (the planner's question of every candidate); then `volume` from the whole hull, timed on its own as
/// `volume_time_us`. The evaluator keeps its memory between calls. Throws graspkit::Error on bad values
/// (a zero normal, a non-positive torque scale).
json quality_json(const grasp::ContactSet& set, grasp::WrenchSpaceEvaluator& evaluator);

}  // namespace graspkit::app
