#include "planning_inputs.h"

#include <graspkit/geometry/mass_properties.h>
#include <graspkit/grasp/descriptions/hand_loading.h>

namespace graspkit::app {

std::vector<geometry::TriangleMesh> EnvironmentInput::load() const {
  std::vector<geometry::TriangleMesh> meshes;
  for (const std::string& path : paths) {
    json ignored;
    meshes.push_back(cleaned_solid(MeshInput{path, units}.load().mesh, ignored));
  }
  return meshes;
}

Environment::Environment(const std::vector<geometry::TriangleMesh>& meshes) {
  surfaces.reserve(meshes.size());
  for (const auto& mesh : meshes) surfaces.emplace_back(mesh);
  for (const auto& s : surfaces) obstacles.meshes.push_back(&s);
}

std::vector<io::SceneGroup> object_and_environment(const geometry::TriangleMesh& object,
                                                   const std::vector<geometry::TriangleMesh>& environment) {
  std::vector<io::SceneGroup> groups{{"object", object, {0.8f, 0.6f, 0.3f}}};
  for (std::size_t k = 0; k < environment.size(); ++k)
    groups.push_back({"env" + std::to_string(k), environment[k], {0.5f, 0.5f, 0.5f}});
  return groups;
}

grasp::HandOptions DescriptionInput::hand(double scale) const {
  grasp::HandOptions options;
  options.scale = scale;
  options.package_paths = package_paths;
  options.config = hand_config;
  return options;
}

grasp::PlannerOptions SearchInput::planner(const geometry::TriangleMesh& object, ParallelFor& pool,
                                           grasp::PlannerOptions planner) const {
  planner.seed = seed;
  planner.count = count;
  planner.max_candidates = max_candidates;
  planner.pool = &pool;
  if (exhaustive)
    planner.patience = 0;
  else if (patience)
    planner.patience = patience;
  planner.wrench = grasp::default_wrench_options(object, geometry::mass_properties(object).center_of_mass);
  planner.wrench.mu = mu;
  planner.wrench.cone_edges = cone_edges;
  using Soft = grasp::PlannerOptions::SoftContacts;
  planner.soft_contacts = contact == "soft" ? Soft::all : contact == "hard" ? Soft::none : Soft::pads;
  planner.torsion = torsion;
  return planner;
}

}  // namespace graspkit::app
