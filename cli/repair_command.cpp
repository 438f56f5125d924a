#include <graspkit/app/mesh_report.h>
#include "commands.h"

#include <graspkit/common/error.h>
#include <graspkit/geometry/mesh_repair.h>
#include <graspkit/geometry/mesh_validity.h>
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
    geometry::RepairReport changes;
    geometry::TriangleMesh repaired = geometry::repair_mesh(loaded.mesh, options->repair, changes);
    geometry::UnionReport united;
    if (options->resolve) {
      geometry::ValidityOptions topology_only;
      topology_only.check_self_intersections = false;
      const geometry::ValidityReport v = geometry::check_validity(repaired, topology_only);
      if (!v.closed || !v.manifold() || !v.oriented)
        throw Error(options->input.path +
                    ": --resolve-self-intersections needs a closed, manifold mesh; after repair it has " +
                    std::to_string(v.boundary_edges) + " boundary edges and " +
                    std::to_string(v.non_manifold_vertices) +
                    " non-manifold vertices (raise --max-hole-edges?)");
      repaired = geometry::resolve_self_intersections(repaired, united);
    }
    io::write_mesh(options->output, repaired);
    json changed = {{"welded_vertices", loaded.welded_vertices + changes.welded_vertices},
                    {"collapsed_faces_removed", changes.collapsed_faces_removed},
                    {"duplicate_faces_removed", changes.duplicate_faces_removed},
                    {"unused_vertices_removed", changes.unused_vertices_removed},
                    {"non_manifold_vertices_split", changes.non_manifold_vertices_split},
                    {"border_edges_stitched", changes.border_edges_stitched},
                    {"degenerate_faces_removed", changes.degenerate_faces_removed},
                    {"holes_filled", changes.holes_filled},
                    {"holes_left", changes.holes_left},
                    {"reoriented", changes.reoriented},
                    {"components_removed", changes.components_removed}};
    if (options->resolve) {
      changed["self_intersecting_pairs_resolved"] = united.self_intersecting_pairs;
      changed["triangles_added_by_the_union"] = united.triangles_added;
    }
    json result = {{"input", options->input.path},
                   {"output", options->output},
                   {"changed", changed},
                   {"mesh", mesh_report(repaired)}};
    std::ostringstream text;
    text << "wrote " << options->output << "\nchanged:\n";
    for (const auto& [key, value] : changed.items()) text << "  " << key << " " << value << "\n";
    text << format_mesh_report(result["mesh"]);
    print_result(result, options->json, text.str());
  });
}

}  // namespace graspkit::cli
