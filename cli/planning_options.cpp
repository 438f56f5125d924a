#include "planning_options.h"

#include <graspkit/geometry/mass_properties.h>
#include <graspkit/grasp/descriptions/hand_loading.h>

namespace graspkit::cli {

void EnvironmentInput::add_to(CLI::App& command) {
  command.add_option("--env", paths,
                     "environment meshes the robots and hands must not enter (a table, a shelf)");
  command.add_option("--env-units", units, "units of the --env meshes (--units is the object's)")
      ->check(CLI::IsMember({"m", "cm", "mm"}))
      ->capture_default_str();
}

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

void DescriptionInput::add_to(CLI::App& command) {
  command.add_option("--package-path", package_paths,
                     "where a URDF's package://NAME/... files are: DIR/NAME/... or DIR/... "
                     "(repeatable)");
  command.add_option("--hand-config", hand_config,
                     "a URDF hand's sidecar JSON (default: FILE.urdf.json beside it, if any)");
}

grasp::HandOptions DescriptionInput::hand(double scale) const {
  grasp::HandOptions options;
  options.scale = scale;
  options.package_paths = package_paths;
  options.config = hand_config;
  return options;
}

void SearchInput::add_to(CLI::App& command, const std::string& count_help) {
  command.add_option("--seed", seed, "sampling seed")->capture_default_str();
  command.add_option("--count", count, count_help)->capture_default_str()->check(CLI::Range(1, 1000000));
  command.add_option("--max-candidates", max_candidates,
                     "stop each plan after this many candidates (0: all)");
  command
      .add_option("--threads", threads,
                  "threads evaluating candidates (0: one per core); the answer is the same for any")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  command.add_option(
      "--patience", patience,
      "stop a plan once its best grasp has not improved over this many candidates (default: the hand's, "
      "40; gripper3 evaluates all)");
  command.add_flag("--exhaustive", exhaustive, "evaluate every candidate of the sampling (no --patience)");
  command.add_option("--mu", mu, "friction coefficient")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command.add_option("--cone-edges", cone_edges, "friction cone edges")
      ->capture_default_str()
      ->check(CLI::Range(3, 64));
  command
      .add_option("--contact", contact,
                  "contact model: auto (pads soft, points hard), hard, or soft (every contact "
                  "with torsional friction)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "hard", "soft"}));
  command.add_option("--torsion", torsion, "a soft contact's torsional friction coefficient (m)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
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

}  // namespace graspkit::cli
