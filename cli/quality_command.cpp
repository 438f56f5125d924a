#include "commands.h"
#include "mesh_report.h"

#include <graspkit/common/error.h>
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/grasp/wrench_space.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

namespace graspkit::cli {
namespace {


geometry::Vec3 vec3(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    throw Error(what + " must be an array of three numbers");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

struct Defaults {
  grasp::WrenchSpaceOptions options;
  bool from_mesh = false;
};

double finite(const json& j, const std::string& what) {
  if (!j.is_number()) throw Error(what + " must be a number");
  const double value = j.get<double>();
  if (!std::isfinite(value)) throw Error(what + " is not finite");
  return value;
}

// One grasp of the input: its contacts and options, the file's values overriding the defaults. The library checks
// the values (positive torque scale, non-zero normals, ...); this checks types and sizes.
std::pair<std::vector<grasp::Contact>, grasp::WrenchSpaceOptions> parse_grasp(const json& j, const Defaults& d) {
  if (!j.is_object() || !j.contains("contacts") || !j["contacts"].is_array()) throw Error("needs a \"contacts\" array");
  if (j["contacts"].size() > grasp::kMaxWrenches / 3)  // before reading a huge file's contacts one by one
    throw Error(std::to_string(j["contacts"].size()) + " contacts: a grasp has at most " +
                std::to_string(grasp::kMaxWrenches / 3));
  std::vector<grasp::Contact> contacts;
  for (std::size_t k = 0; k < j["contacts"].size(); ++k) {
    const json& c = j["contacts"][k];
    const std::string what = "contact " + std::to_string(k);
    if (!c.is_object() || !c.contains("position") || !c.contains("normal")) throw Error(what + " needs a position and a normal");
    contacts.push_back({vec3(c["position"], what + ": position"), vec3(c["normal"], what + ": normal")});
    if (!contacts.back().position.allFinite() || !contacts.back().normal.allFinite())
      throw Error(what + ": position and normal must be finite");
  }
  grasp::WrenchSpaceOptions o = d.options;
  if (j.contains("mu")) o.mu = finite(j["mu"], "mu");
  if (j.contains("cone_edges")) {
    const double edges = finite(j["cone_edges"], "cone_edges");
    if (edges != std::floor(edges)) throw Error("cone_edges must be a whole number");
    o.cone_edges = int(std::clamp(edges, -1.0, 1e6));
  }
  if (j.contains("center")) {
    o.center = vec3(j["center"], "center");
  } else if (!d.from_mesh && !contacts.empty()) {
    o.center.setZero();  // without a mesh: the contacts' centroid
    for (const auto& c : contacts) o.center += c.position;
    o.center /= double(contacts.size());
  }
  if (j.contains("torque_scale")) {
    o.torque_scale = finite(j["torque_scale"], "torque_scale");
  } else if (!d.from_mesh) {  // without a mesh: the largest distance from the centre to a contact
    o.torque_scale = 0;
    for (const auto& c : contacts) o.torque_scale = std::max(o.torque_scale, (c.position - o.center).norm());
    if (o.torque_scale == 0) o.torque_scale = 1;
  }
  return {contacts, o};
}

}  // namespace

void add_quality_command(CLI::App& app) {
  struct Options {
    std::string file;
    MeshInput mesh;
    double mu = 0.5;
    int cone_edges = 8;
    std::string norm = "l1";
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "quality", "force closure and Ferrari-Canny epsilon of contact sets (a JSON object, or a list of them)");
  command->add_option("contacts", options->file, "JSON: {contacts: [{position, normal}], mu, cone_edges, center, "
                                                 "torque_scale}, or a list of such objects")
      ->required();
  command->add_option("--mesh", options->mesh.path,
                      "object mesh, repaired into a solid as plan does: its centre of mass and torque scale (largest "
                      "centre-vertex distance) by default");
  command->add_option("--units", options->mesh.units, "length unit of the mesh")
      ->check(CLI::IsMember({"m", "cm", "mm"}));
  command->add_option("--mu", options->mu, "default friction coefficient")->capture_default_str();
  command->add_option("--cone-edges", options->cone_edges, "default friction cone edges")->capture_default_str();
  command->add_option("--norm", options->norm, "l1 (hull of the cone edges) or linf (Minkowski sum of the cones)")
      ->check(CLI::IsMember({"l1", "linf"}))
      ->capture_default_str();
  command->add_flag("--json", options->json, "print the result as JSON");
  command->callback([options] {
    std::ifstream in(options->file);
    if (!in) throw Error(options->file + ": cannot open for reading");
    json input;
    try {
      input = json::parse(in);
    } catch (const json::exception& e) {
      throw Error(options->file + ": not valid JSON (" + e.what() + ")");
    }
    Defaults defaults;
    defaults.options.mu = options->mu;
    defaults.options.cone_edges = options->cone_edges;
    defaults.options.norm = options->norm == "linf" ? grasp::WrenchNorm::linf : grasp::WrenchNorm::l1;
    if (!options->mesh.path.empty()) {
      // The solid the mesh bounds, repaired as plan and handover repair it (an open scan's holes filled): the
      // centre of mass of what is held.
      json repaired;
      const geometry::TriangleMesh solid = cleaned_solid(options->mesh.load().mesh, repaired);
      const geometry::MassProperties mass = geometry::mass_properties(solid);
      if (!(mass.volume > 0)) throw Error(options->mesh.path + ": encloses no volume, even repaired: no centre of mass");
      defaults.from_mesh = true;
      const grasp::WrenchSpaceOptions from_mesh = grasp::default_wrench_options(solid, mass.center_of_mass);
      defaults.options.center = from_mesh.center;
      defaults.options.torque_scale = from_mesh.torque_scale;
    }
    const bool batch = input.is_array();
    const json items = batch ? input : json::array({input});
    grasp::WrenchSpaceEvaluator evaluator;
    json results = json::array();
    std::ostringstream text;
    for (std::size_t i = 0; i < items.size(); ++i) {
      // Every problem of grasp i, in its shape or its values, named by the file and i.
      const std::string where = options->file + ": grasp " + std::to_string(i) + ": ";
      std::pair<std::vector<grasp::Contact>, grasp::WrenchSpaceOptions> grasp;
      grasp::GraspQuality q;
      double us = 0;
      try {
        grasp = parse_grasp(items[i], defaults);
        const auto start = std::chrono::steady_clock::now();
        q = evaluator.evaluate(grasp.first, grasp.second);
        us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
      } catch (const json::exception& e) {
        throw Error(where + e.what());
      } catch (const Error& e) {
        throw Error(where + e.what());
      }
      results.push_back({{"status", grasp::to_string(q.status)},
                         {"force_closure", q.force_closure},
                         {"epsilon", q.epsilon},
                         {"volume", q.volume},
                         {"time_us", us}});
      text << i << ": " << grasp::to_string(q.status) << ", epsilon " << q.epsilon << ", volume " << q.volume << ", "
           << us << " us\n";
    }
    print_result(batch ? results : results[0], options->json, text.str());
  });
}

}  // namespace graspkit::cli
