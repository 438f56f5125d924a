#include "physics_report.h"

#include <graspkit/common/error.h>
#include <graspkit/decomposition/convex_decomposition.h>

#include <filesystem>
#include <fstream>

namespace graspkit::app {

physics::PhysicsOptions PhysicsInput::options(const grasp::PlannerOptions& planner) const {
  physics::PhysicsOptions o;
  o.density = density;
  o.mu = planner.wrench.mu;
  o.torsion = planner.torsion;
  return o;
}

physics::ObjectBody physics_object(const geometry::TriangleMesh& solid, double density,
                                   ParallelFor& threads) {
  decomposition::ConvexDecompositionOptions options;
  options.pool = &threads;
  return physics::object_body(solid, decomposition::convex_decomposition(solid, options), density);
}

bool soft_contacts(const grasp::HandModel& hand, const grasp::PlannerOptions& planner) {
  using Soft = grasp::PlannerOptions::SoftContacts;
  return planner.soft_contacts == Soft::all || (planner.soft_contacts == Soft::pads && hand.pads);
}

json verdict_json(const physics::PhysicsVerdict& verdict) {
  json trials = json::array();
  for (const physics::Trial& t : verdict.trials)
    trials.push_back({{"direction", json_vector(t.direction)},
                      {"held", t.held},
                      {"displacement", t.displacement},
                      {"rotation", t.rotation}});
  json out = {
      {"held", verdict.held}, {"trials", trials}, {"contacts_after_squeeze", verdict.contacts_after_squeeze}};
  if (!verdict.stable) out["diverged"] = true;
  return out;
}

json physics_summary(const physics::ObjectBody& object, const physics::PhysicsOptions& options,
                     double time_ms) {
  return {{"engine", physics::engine_version()},
          {"density", options.density},
          {"mass", object.mass},
          {"mu", options.mu},
          {"timestep", options.timestep},
          {"parts", object.parts.size()},
          {"concavity", object.concavity},
          {"time_ms", time_ms}};
}

void write_scene_file(const std::string& directory, const std::string& name, const std::string& xml) {
  std::error_code ignored;
  std::filesystem::create_directories(directory, ignored);
  const std::string path = (std::filesystem::path(directory) / name).string();
  std::ofstream out(path);
  out << xml;
  if (!out.flush()) throw Error(path + ": cannot write the scene");
}

}  // namespace graspkit::app
