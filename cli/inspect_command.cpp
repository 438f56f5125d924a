#include <graspkit/app/mesh_report.h>
#include "commands.h"

#include <memory>

namespace graspkit::cli {

void add_inspect_command(CLI::App& app) {
  struct Options {
    MeshInput input;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("inspect", "validity, mass properties and principal axes of a mesh");
  add_mesh_input(*command, options->input);
  command->add_flag("--json", options->json, "print the result as JSON");
  command->callback([options] {
    const io::LoadedMesh loaded = options->input.load();
    json report = mesh_report(loaded.mesh);
    report["file"] = options->input.path;
    report["welded_vertices"] = loaded.welded_vertices;
    print_result(report, options->json, format_mesh_report(report));
  });
}

}  // namespace graspkit::cli
