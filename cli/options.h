// The command line's options of the application layer's inputs (app/): what every command that reads a mesh,
// plans or tests in physics offers, bound to the typed inputs it fills; and the answer printed as JSON or
// text.
#pragma once

#include <graspkit/app/physics_report.h>
#include <graspkit/app/planning_inputs.h>

#include <CLI/CLI.hpp>

#include <string>

namespace graspkit::cli {

using namespace graspkit::app;  // the commands bind and render the application layer's types

void add_mesh_input(CLI::App& command, MeshInput& input, const std::string& what = "mesh file");
/// --env, --env-units.
void add_environment_options(CLI::App& command, EnvironmentInput& input);
/// --package-path (package://NAME/...), --hand-config (a URDF hand's sidecar).
void add_description_options(CLI::App& command, DescriptionInput& input);
/// --seed, --count (`count_help` says what it counts), --threads, --patience, --mu, --cone-edges, ...
void add_search_options(CLI::App& command, SearchInput& input, const std::string& count_help);
/// --physics, --density, --mjcf; `filter`: whether --physics filter is offered (a hand-over reports only).
void add_physics_options(CLI::App& command, PhysicsInput& input, bool filter);
/// An error message as the user reads it: prefixed with the mesh file's path when it names no file (the
/// geometry below the commands knows meshes, not where they came from).
std::string naming_the_input(const std::string& message);
/// Prints `result` as JSON (`json`) or through `text`.
void print_result(const json& result, bool json, const std::string& text);

}  // namespace graspkit::cli
