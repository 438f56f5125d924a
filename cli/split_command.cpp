#include <graspkit/app/mesh_report.h>
#include "commands.h"

#include <graspkit/common/error.h>
#include <graspkit/decomposition/convex_decomposition.h>
#include <graspkit/decomposition/inertial_decomposition.h>
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/geometry/mesh_validity.h>
#include <graspkit/geometry/plane_split.h>
#include <graspkit/io/mesh_writer.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <sstream>

namespace graspkit::cli {
namespace {

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Volume, size and topology of a written part, as `split` and `decompose` list them.
json part_summary(const geometry::TriangleMesh& mesh, const std::string& file) {
  geometry::ValidityOptions fast;
  fast.check_self_intersections = false;
  const geometry::ValidityReport v = geometry::check_validity(mesh, fast);
  return {{"file", file},
          {"volume", geometry::mass_properties(mesh).volume},
          {"triangles", mesh.triangles.size()},
          {"closed", v.closed},
          {"manifold", v.manifold()},
          {"components", v.components},
          {"genus", v.genus ? json(*v.genus) : json(nullptr)}};
}

geometry::Plane parse_plane(const std::vector<double>& values) {
  if (values.size() != 6) throw Error("--plane takes six numbers: px,py,pz,nx,ny,nz");
  return {geometry::Vec3(values[0], values[1], values[2]), geometry::Vec3(values[3], values[4], values[5])};
}

}  // namespace

void add_split_command(CLI::App& app) {
  struct Options {
    MeshInput input;
    int axis = -1;
    std::vector<double> plane;
    std::string prefix;
    std::string format = "off";
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("split", "cut a closed mesh by a plane into two closed meshes with caps");
  add_mesh_input(*command, options->input);
  auto* axis = command
                   ->add_option("--axis", options->axis,
                                "cut through the centre of mass, normal to principal axis 0, 1 or 2")
                   ->check(CLI::Range(0, 2));
  auto* plane = command->add_option("--plane", options->plane, "the plane as px,py,pz,nx,ny,nz (metres)")
                    ->delimiter(',')
                    ->expected(6);
  axis->excludes(plane);
  command
      ->add_option("-o,--output", options->prefix,
                   "prefix of the part files: PREFIX.below.EXT, PREFIX.above.EXT")
      ->required();
  command->add_option("--format", options->format, "part file format")
      ->check(CLI::IsMember({"off", "obj", "ply", "stl"}))
      ->capture_default_str();
  command->add_flag("--json", options->json, "print the result as JSON");
  command->callback([options, axis, plane] {
    if ((axis->count() > 0) == (plane->count() > 0))
      throw CLI::ValidationError("split", "give exactly one of --axis or --plane");
    json repaired;
    const geometry::TriangleMesh mesh = cleaned_solid(options->input.load().mesh, repaired);
    geometry::Plane cut_plane;
    if (options->axis >= 0) {
      cut_plane = decomposition::inertial_cut_plane(decomposition::whole_object(mesh), options->axis);
    } else {
      cut_plane = parse_plane(options->plane);
    }
    const auto start = std::chrono::steady_clock::now();
    geometry::SplitResult result = geometry::split(mesh, cut_plane);
    const double time_ms = milliseconds_since(start);

    json parts = json::array();
    std::ostringstream text;
    for (auto [side, name] : {std::pair{&result.below, "below"}, std::pair{&result.above, "above"}}) {
      if (side->mesh.empty()) continue;
      const std::string file = options->prefix + "." + name + "." + options->format;
      io::write_mesh(file, side->mesh);
      json part = part_summary(side->mesh, file);
      part["side"] = name;
      part["cap_triangles"] = side->cap_triangles;
      text << name << ": " << file << ", " << part["triangles"] << " triangles, volume " << part["volume"]
           << " m^3, " << (part["closed"].get<bool>() ? "closed" : "open") << "\n";
      parts.push_back(part);
    }
    const json out = {
        {"input_volume", geometry::mass_properties(mesh).volume},
        {"repaired", repaired},
        {"plane", {{"point", json_vector(cut_plane.point)}, {"normal", json_vector(cut_plane.normal)}}},
        {"parts", parts},
        {"cut_vertices", result.cut_vertices},
        {"time_ms", time_ms}};
    text << "split in " << time_ms << " ms\n";
    print_result(out, options->json, text.str());
  });
}

namespace {

struct DecomposeOptions {
  MeshInput input;
  int depth = 1;
  std::vector<int> axes = {0, 1, 2};
  bool convex = false;
  double max_concavity = 0;
  int max_parts = 64;
  int threads = 0;
  std::string directory;
  std::string format = "off";
  bool json = false;
};

// Algorithm 2: the leaves of the inertial-axes decomposition.
void run_inertial_decomposition(const DecomposeOptions& options, const geometry::TriangleMesh& mesh,
                                json repaired) {
  decomposition::DecompositionOptions settings;
  settings.depth = options.depth;
  for (int k = 0; k < 3; ++k) settings.axis_order[k] = options.axes[k % options.axes.size()];
  const auto start = std::chrono::steady_clock::now();
  const decomposition::Decomposition tree = decomposition::decompose(mesh, settings);
  const double time_ms = milliseconds_since(start);

  std::filesystem::create_directories(options.directory);
  json components = json::array();
  std::ostringstream text;
  for (const decomposition::Component* c : tree.leaves()) {
    const std::string file = options.directory + "/component_" + c->path + "." + options.format;
    io::write_mesh(file, c->mesh);
    json entry = part_summary(c->mesh, file);
    entry["path"] = c->path;
    entry["center_of_mass"] = json_vector(c->mass.center_of_mass);
    text << c->path << ": " << file << ", " << entry["triangles"] << " triangles, volume " << entry["volume"]
         << " m^3\n";
    components.push_back(entry);
  }
  const json out = {{"input_volume", tree.nodes.front().mass.volume},
                    {"repaired", repaired},
                    {"components", components},
                    {"time_ms", time_ms}};
  text << components.size() << " components in " << time_ms << " ms\n";
  print_result(out, options.json, text.str());
}

// SPEC §15: convex parts for a physics engine, DIR/part<k>.<format>.
void run_convex_decomposition(const DecomposeOptions& options, const geometry::TriangleMesh& mesh,
                              json repaired) {
  decomposition::ConvexDecompositionOptions settings;
  settings.max_concavity = options.max_concavity;
  settings.max_parts = options.max_parts;
  settings.threads = options.threads;
  const auto start = std::chrono::steady_clock::now();
  const decomposition::ConvexDecomposition result = decomposition::convex_decomposition(mesh, settings);
  const double time_ms = milliseconds_since(start);

  std::filesystem::create_directories(options.directory);
  json files = json::array();
  for (std::size_t k = 0; k < result.parts.size(); ++k) {
    const std::string file = options.directory + "/part" + std::to_string(k) + "." + options.format;
    io::write_mesh(file, result.parts[k].hull);
    json entry = part_summary(result.parts[k].hull, file);
    entry["concavity"] = result.parts[k].concavity;
    files.push_back(entry);
  }
  const json out = {{"parts", result.parts.size()},
                    {"max_concavity", result.max_concavity},
                    {"concavity_bound", result.bound},
                    {"diagonal", geometry::bounding_box(mesh).diagonal()},
                    {"input_volume", geometry::mass_properties(mesh).volume},
                    {"files", files},
                    {"repaired", repaired},
                    {"time_ms", time_ms}};
  std::ostringstream text;
  text << result.parts.size() << " convex parts in " << options.directory << ", concavity "
       << result.max_concavity << " m (bound " << result.bound << " m), in " << time_ms << " ms\n";
  print_result(out, options.json, text.str());
}

}  // namespace

void add_decompose_command(CLI::App& app) {
  auto options = std::make_shared<DecomposeOptions>();
  CLI::App* command = app.add_subcommand(
      "decompose",
      "inertial-axes decomposition: recursive cuts through each part's centre of mass (Algorithm 2), "
      "or with --convex convex parts for a physics engine");
  add_mesh_input(*command, options->input);
  command->add_option("--depth", options->depth, "levels of cuts")
      ->check(CLI::Range(0, 20))
      ->capture_default_str();
  command->add_option("--axes", options->axes, "principal axis cut at each level, repeating (e.g. 0,1,2)")
      ->delimiter(',')
      ->expected(1, 3)
      ->check(CLI::Range(0, 2));
  auto* convex = command->add_flag(
      "--convex", options->convex,
      "convex parts whose union holds the mesh, each within --max-concavity of its surface");
  command
      ->add_option("--max-concavity", options->max_concavity,
                   "metres (default: 1% of the bounding-box diagonal)")
      ->check(CLI::PositiveNumber)
      ->needs(convex);
  command->add_option("--max-parts", options->max_parts, "at most this many convex parts")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str()
      ->needs(convex);
  command
      ->add_option("--threads", options->threads, "threads (0: one per core); the parts are the same for any")
      ->check(CLI::Range(0, 256))
      ->capture_default_str()
      ->needs(convex);
  command->add_option("-o,--output", options->directory, "directory for the component files")->required();
  command->add_option("--format", options->format, "component file format")
      ->check(CLI::IsMember({"off", "obj", "ply", "stl"}))
      ->capture_default_str();
  command->add_flag("--json", options->json, "print the result as JSON");
  command->callback([options] {
    json repaired;
    const geometry::TriangleMesh mesh = cleaned_solid(options->input.load().mesh, repaired);
    if (options->convex)
      run_convex_decomposition(*options, mesh, repaired);
    else
      run_inertial_decomposition(*options, mesh, repaired);
  });
}

}  // namespace graspkit::cli
