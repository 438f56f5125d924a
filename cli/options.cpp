#include "options.h"

#include <iostream>
#include <regex>
#include <vector>

namespace graspkit::cli {

namespace {

// The mesh inputs of every command; only the command that runs has a path.
std::vector<const app::MeshInput*>& mesh_inputs() {
  static std::vector<const app::MeshInput*> inputs;
  return inputs;
}

}  // namespace

void add_mesh_input(CLI::App& command, app::MeshInput& input, const std::string& what) {
  mesh_inputs().push_back(&input);
  command.add_option("mesh", input.path, what + " (OBJ, OFF, PLY, STL, or any format assimp reads)")
      ->required();
  command.add_option("--units", input.units, "length unit of the file; results are in metres")
      ->check(CLI::IsMember({"m", "cm", "mm"}))
      ->capture_default_str();
}

void add_environment_options(CLI::App& command, app::EnvironmentInput& input) {
  command.add_option("--env", input.paths,
                     "environment meshes the robots and hands must not enter (a table, a shelf)");
  command.add_option("--env-units", input.units, "units of the --env meshes (--units is the object's)")
      ->check(CLI::IsMember({"m", "cm", "mm"}))
      ->capture_default_str();
}

void add_description_options(CLI::App& command, app::DescriptionInput& input) {
  command.add_option("--package-path", input.package_paths,
                     "where a URDF's package://NAME/... files are: DIR/NAME/... or DIR/... "
                     "(repeatable)");
  command.add_option("--hand-config", input.hand_config,
                     "a URDF hand's sidecar JSON (default: FILE.urdf.json beside it, if any)");
}

void add_search_options(CLI::App& command, app::SearchInput& input, const std::string& count_help) {
  command.add_option("--seed", input.seed, "sampling seed")->capture_default_str();
  command.add_option("--count", input.count, count_help)
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  command.add_option("--max-candidates", input.max_candidates,
                     "stop each plan after this many candidates (0: all)");
  command
      .add_option("--threads", input.threads,
                  "threads evaluating candidates (0: one per core); the answer is the same for any")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  command.add_option(
      "--patience", input.patience,
      "stop a plan once its best grasp has not improved over this many candidates (default: the hand's, "
      "40; gripper3 evaluates all)");
  command.add_flag("--exhaustive", input.exhaustive,
                   "evaluate every candidate of the sampling (no --patience)");
  command.add_option("--mu", input.mu, "friction coefficient")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command.add_option("--cone-edges", input.cone_edges, "friction cone edges")
      ->capture_default_str()
      ->check(CLI::Range(3, 64));
  command
      .add_option("--contact", input.contact,
                  "contact model: auto (pads soft, points hard), hard, or soft (every contact "
                  "with torsional friction)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "hard", "soft"}));
  command.add_option("--torsion", input.torsion, "a soft contact's torsional friction coefficient (m)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
}

void add_physics_options(CLI::App& command, app::PhysicsInput& input, bool filter) {
  auto* physics = command.add_option(
      "--physics", input.mode,
      filter ? "test the grasps in MuJoCo (report), or return only grasps that hold (filter)"
             : "test the hand-over in MuJoCo: both squeeze, the giver opens, the receiver holds");
  physics->check(CLI::IsMember(filter ? std::vector<std::string>{"report", "filter"}
                                      : std::vector<std::string>{"report"}));
  command.add_option("--density", input.density, "the object's density for the physics test (kg/m^3)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command
      .add_option("--mjcf", input.mjcf,
                  "write each tested scene as MJCF into this directory (MuJoCo's viewer replays it)")
      ->needs(physics);
}

void print_result(const json& result, bool as_json, const std::string& text) {
  if (as_json)
    std::cout << result.dump(2) << "\n";
  else
    std::cout << text;
}

std::string naming_the_input(const std::string& message) {
  // A file's name as messages write it: a path, or a word with an extension (hand.json, mug.obj:).
  static const std::regex names_a_file(R"([/\\]|[A-Za-z0-9_-]\.[A-Za-z][A-Za-z0-9]{1,4}\b)");
  if (std::regex_search(message, names_a_file)) return message;
  for (const app::MeshInput* input : mesh_inputs())
    if (!input->path.empty()) return input->path + ": " + message;
  return message;
}

}  // namespace graspkit::cli
