#include <graspkit/app/mesh_report.h>
#include <graspkit/app/quality_report.h>
#include "commands.h"

#include <graspkit/common/error.h>
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/grasp/wrench/contact_sets.h>
#include <graspkit/grasp/wrench/wrench_space.h>

#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>

namespace graspkit::cli {

namespace {

struct QualityOptions {
  std::string file;
  MeshInput mesh;
  double mu = 0.5;
  int cone_edges = 8;
  std::string norm = "l1";
  bool json = false;
};

// The wrench space a contact set gets unless it says otherwise: --mu, --cone-edges, --norm, and the mesh's
// centre of mass and torque scale when --mesh is given.
grasp::WrenchSpaceOptions quality_defaults(const QualityOptions& options) {
  grasp::WrenchSpaceOptions defaults;
  defaults.mu = options.mu;
  defaults.cone_edges = options.cone_edges;
  defaults.norm = options.norm == "linf" ? grasp::WrenchNorm::linf : grasp::WrenchNorm::l1;
  if (!options.mesh.path.empty()) {
    // The solid the mesh bounds, repaired as plan and handover repair it (an open scan's holes filled): the
    // centre of mass of what is held.
    json repaired;
    const geometry::TriangleMesh solid = cleaned_solid(options.mesh.load().mesh, repaired);
    const geometry::MassProperties mass = geometry::mass_properties(solid);
    if (!(mass.volume > 0))
      throw Error(options.mesh.path + ": encloses no volume, even repaired: no centre of mass");
    const grasp::WrenchSpaceOptions from_mesh = grasp::default_wrench_options(solid, mass.center_of_mass);
    defaults.center = from_mesh.center;
    defaults.torque_scale = from_mesh.torque_scale;
  }
  return defaults;
}

// Evaluates every contact set of the file and prints the answer.
void run_quality(const QualityOptions& options) {
  std::ifstream in(options.file, std::ios::binary);
  if (!in) throw Error(options.file + ": cannot open for reading");
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const grasp::WrenchSpaceOptions defaults = quality_defaults(options);
  grasp::ContactSetDocument document;
  try {
    document = grasp::parse_contact_sets(content, defaults, !options.mesh.path.empty());
  } catch (const Error& e) {
    throw Error(options.file + ": " + e.what());
  }
  grasp::WrenchSpaceEvaluator evaluator;
  json results = json::array();
  std::ostringstream text;
  for (std::size_t i = 0; i < document.sets.size(); ++i) {
    json q;
    try {  // the values: positive torque scale, non-zero normals, ...
      q = app::quality_json(document.sets[i], evaluator);
    } catch (const Error& e) {
      throw Error(options.file + ": grasp " + std::to_string(i) + ": " + e.what());
    }
    text << i << ": " << q["status"].get<std::string>() << ", epsilon " << q["epsilon"].get<double>()
         << ", volume " << q["volume"].get<double>() << ", " << q["time_us"].get<double>() << " us (volume "
         << q["volume_time_us"].get<double>() << " us)\n";
    results.push_back(std::move(q));
  }
  print_result(document.is_list ? results : results[0], options.json, text.str());
}

}  // namespace

void add_quality_command(CLI::App& app) {
  auto options = std::make_shared<QualityOptions>();
  CLI::App* command = app.add_subcommand(
      "quality",
      "force closure and Ferrari-Canny epsilon of contact sets (a JSON object, or a list of them)");
  command
      ->add_option("contacts", options->file,
                   "JSON: {contacts: [{position, normal}], mu, cone_edges, center, "
                   "torque_scale}, or a list of such objects")
      ->required();
  command->add_option(
      "--mesh", options->mesh.path,
      "object mesh, repaired into a solid as plan does: its centre of mass and torque scale (largest "
      "centre-vertex distance) by default");
  command->add_option("--units", options->mesh.units, "length unit of the mesh")
      ->check(CLI::IsMember({"m", "cm", "mm"}));
  command->add_option("--mu", options->mu, "default friction coefficient")->capture_default_str();
  command->add_option("--cone-edges", options->cone_edges, "default friction cone edges")
      ->capture_default_str();
  command
      ->add_option("--norm", options->norm,
                   "l1 (hull of the cone edges) or linf (Minkowski sum of the cones)")
      ->check(CLI::IsMember({"l1", "linf"}))
      ->capture_default_str();
  command->add_flag("--json", options->json, "print the result as JSON");
  command->callback([options] { run_quality(*options); });
}

}  // namespace graspkit::cli
