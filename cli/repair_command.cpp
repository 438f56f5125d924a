#include "commands.h"

#include <graspkit/app/repair.h>
#include <graspkit/io/mesh_writer.h>

#include <memory>
#include <sstream>

namespace graspkit::cli {

void add_repair_command(CLI::App& app) {
  struct Options {
    MeshInput input;
    std::string output;
    geometry::RepairOptions repair;
    bool resolve = false;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "repair",
      "weld, remove degenerate faces, split non-manifold vertices, stitch, fill holes, orient outward");
  add_mesh_input(*command, options->input, "mesh to repair");
  command
      ->add_option("-o,--output", options->output, "repaired mesh (.off, .obj, .ply, .stl; full precision)")
      ->required();
  command
      ->add_option("--max-hole-edges", options->repair.max_hole_edges,
                   "fill holes bounded by at most this many edges (0: fill none)")
      ->capture_default_str();
  command->add_flag("--keep-largest", options->repair.keep_largest_component,
                    "keep only the connected component with the most triangles");
  command->add_flag("--resolve-self-intersections", options->resolve,
                    "then make one solid of the union of parts that overlap (closed input only)");
  command->add_flag("--json", options->json, "print the result as JSON");
  command->callback([options] {
    const io::LoadedMesh loaded = options->input.load();
    const RepairJob job{options->repair, options->resolve, loaded.welded_vertices, options->input.path};
    const RepairOutcome repaired = app::repair(loaded.mesh, job);
    io::write_mesh(options->output, repaired.mesh);
    const json& changed = repaired.changed;
    json result = {{"input", options->input.path},
                   {"output", options->output},
                   {"changed", changed},
                   {"mesh", mesh_report(repaired.mesh)}};
    std::ostringstream text;
    text << "wrote " << options->output << "\nchanged:\n";
    for (const auto& [key, value] : changed.items()) text << "  " << key << " " << value << "\n";
    text << format_mesh_report(result["mesh"]);
    print_result(result, options->json, text.str());
  });
}

}  // namespace graspkit::cli
