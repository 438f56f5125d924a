// What `plan` and `handover` share of the physics test (SPEC §15): --physics, --density, --mjcf; the object's
// body from the solid planned on; the verdicts as JSON.
#pragma once

#include "mesh_report.h"

#include <graspkit/common/parallel_for.h>
#include <graspkit/grasp/planning/grasp_planner.h>
#include <graspkit/physics/grasp_physics.h>

#include <string>

namespace graspkit::app {

struct PhysicsInput {
  std::string mode;      // empty (off), "report" or "filter"
  double density = 500;  // kg/m³
  std::string mjcf;      // directory for the scenes; empty: none
  bool on() const { return !mode.empty(); }
  /// The physics options of a plan with `planner`'s μ and torsion.
  physics::PhysicsOptions options(const grasp::PlannerOptions& planner) const;
};

/// The object as a free body: `solid`'s convex decomposition (SPEC §15 defaults, on `threads`) and exact mass
/// properties.
physics::ObjectBody physics_object(const geometry::TriangleMesh& solid, double density, ParallelFor& threads);

/// Whether a hand's contacts are soft as `planner` asks (pads, all, none).
bool soft_contacts(const grasp::HandModel& hand, const grasp::PlannerOptions& planner);

/// A grasp's `physics`: held, its six trials, the contacts after the squeeze.
json verdict_json(const physics::PhysicsVerdict& verdict);
/// The answer's `physics`: engine, density, mass, μ, time step, convex parts, concavity, time.
json physics_summary(const physics::ObjectBody& object, const physics::PhysicsOptions& options,
                     double time_ms);

/// Writes `xml` as DIR/NAME (DIR made when missing).
void write_scene_file(const std::string& directory, const std::string& name, const std::string& xml);

}  // namespace graspkit::app
