// The Python package's native part (`graspkit._graspkit`): meshes as numpy arrays, and every command as a
// function of the application layer (app/: the same typed jobs the command line fills from its options),
// answering with the command's JSON as Python objects, poses as (4, 4) arrays. Planning releases the GIL.
#include <graspkit/app/batch.h>
#include <graspkit/app/export.h>
#include <graspkit/app/hand_report.h>
#include <graspkit/app/jobs.h>
#include <graspkit/app/mesh_report.h>
#include <graspkit/app/quality_report.h>
#include <graspkit/app/repair.h>

#include <graspkit/common/error.h>
#include <graspkit/decomposition/convex_decomposition.h>
#include <graspkit/decomposition/inertial_decomposition.h>
#include <graspkit/geometry/plane_split.h>
#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/grasp/wrench/contact_sets.h>
#include <graspkit/io/mesh_writer.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

namespace py = pybind11;
using namespace pybind11::literals;

namespace graspkit::python {
namespace {

using app::json;
using geometry::TriangleMesh;

py::object to_python(const json& j, const std::string& key = "") {
  switch (j.type()) {
    case json::value_t::null:
      return py::none();
    case json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case json::value_t::number_integer:
      return py::int_(j.get<long long>());
    case json::value_t::number_unsigned:
      return py::int_(j.get<unsigned long long>());
    case json::value_t::number_float:
      return py::float_(j.get<double>());
    case json::value_t::string:
      return py::str(j.get<std::string>());
    case json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = to_python(it.value(), it.key());
      return d;
    }
    case json::value_t::array: {
      const bool pose = key.size() >= 5 && key.compare(key.size() - 5, 5, "_pose") == 0 && j.size() == 4;
      if (pose) {
        py::array_t<double> a({4, 4});
        auto m = a.mutable_unchecked<2>();
        for (int r = 0; r < 4; ++r)
          for (int c = 0; c < 4; ++c) m(r, c) = j[r][c].get<double>();
        return std::move(a);
      }
      py::list l;
      for (const json& v : j) l.append(to_python(v));
      return std::move(l);
    }
    default:
      return py::none();
  }
}

py::array_t<double> vertices_of(const TriangleMesh& mesh) {
  py::array_t<double> a({py::ssize_t(mesh.vertices.size()), py::ssize_t(3)});
  auto m = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < py::ssize_t(mesh.vertices.size()); ++i)
    for (int k = 0; k < 3; ++k) m(i, k) = mesh.vertices[i][k];
  return a;
}

py::array_t<std::int64_t> triangles_of(const TriangleMesh& mesh) {
  py::array_t<std::int64_t> a({py::ssize_t(mesh.triangles.size()), py::ssize_t(3)});
  auto m = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < py::ssize_t(mesh.triangles.size()); ++i)
    for (int k = 0; k < 3; ++k) m(i, k) = mesh.triangles[i][k];
  return a;
}

TriangleMesh make_mesh(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& vertices,
    const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& triangles) {
  if (vertices.ndim() != 2 || vertices.shape(1) != 3) throw Error("vertices must be an (n, 3) array");
  if (triangles.ndim() != 2 || triangles.shape(1) != 3) throw Error("triangles must be an (m, 3) array");
  TriangleMesh mesh;
  auto v = vertices.unchecked<2>();
  auto t = triangles.unchecked<2>();
  for (py::ssize_t i = 0; i < vertices.shape(0); ++i) {
    const geometry::Vec3 p(v(i, 0), v(i, 1), v(i, 2));
    if (!p.allFinite()) throw Error("vertex " + std::to_string(i) + " is not finite");
    mesh.vertices.push_back(p);
  }
  for (py::ssize_t i = 0; i < triangles.shape(0); ++i) {
    geometry::Triangle tri;
    for (int k = 0; k < 3; ++k) {
      if (t(i, k) < 0 || t(i, k) >= vertices.shape(0))
        throw Error("triangle " + std::to_string(i) + " has a vertex index out of range");
      tri[k] = std::int32_t(t(i, k));
    }
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

geometry::Vec3 vec3(const py::object& o, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(o);
  if (!a || a.size() != 3) throw Error(std::string(what) + " must be three numbers");
  return {a.at(0), a.at(1), a.at(2)};
}

// The environment: file paths (read as the CLI reads --env) or meshes (in metres).
void add_environment(const py::object& env, app::EnvironmentInput& paths, std::vector<TriangleMesh>& meshes) {
  for (const py::handle item : env) {
    if (py::isinstance<py::str>(item))
      paths.paths.push_back(item.cast<std::string>());
    else
      meshes.push_back(item.cast<TriangleMesh>());
  }
}

app::SearchInput search(std::uint64_t seed, int count, int threads, double mu, int cone_edges,
                        const std::string& contact, std::optional<std::size_t> patience) {
  app::SearchInput s;
  s.seed = seed;
  s.count = count;
  s.threads = threads;
  s.mu = mu;
  s.cone_edges = cone_edges;
  s.contact = contact;
  s.patience = patience;
  return s;
}

std::string base_text(const py::object& base) {
  if (base.is_none()) return "";
  if (py::isinstance<py::str>(base)) return base.cast<std::string>();
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(base);
  if (!a || a.size() != 4) throw Error("base must be (x, y, z, yaw)");
  char text[160];
  std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g,%.17g", a.at(0), a.at(1), a.at(2), a.at(3));
  return text;
}

// A plan's job from plan()'s arguments (and batch_item()'s): what `graspkit plan` fills from its options.
app::PlanJob plan_job(const std::string& hand, const py::object& env, std::uint64_t seed, int count,
                      const py::object& robot, const py::object& base, int threads, double mu, int cone_edges,
                      const std::string& contact, std::optional<std::size_t> patience, double hand_scale,
                      double height, const std::vector<std::string>& package_paths,
                      const std::string& hand_config, const std::string& physics, double density,
                      const std::string& mjcf) {
  app::PlanJob job;
  if (!physics.empty() && physics != "report" && physics != "filter")
    throw Error("physics must be \"\", \"report\" or \"filter\"");
  job.physics = {physics, density, mjcf};
  job.hand = hand;
  job.hand_scale = hand_scale;
  if (!robot.is_none()) job.robot = robot.cast<std::string>(), job.hand.clear();
  job.base = base_text(base);
  job.height = height;
  add_environment(env, job.environment, job.environment_meshes);
  job.descriptions.package_paths = package_paths;
  job.descriptions.hand_config = hand_config;
  job.search = search(seed, count, threads, mu, cone_edges, contact, patience);
  return job;
}

// The module's meshes: the type, reading, inspecting.
void bind_meshes(py::module_& m) {
  using namespace graspkit;
  py::class_<TriangleMesh>(m, "Mesh",
                           "A triangle mesh: vertices (n, 3) float64 in metres, triangles (m, 3) int64.")
      .def(py::init(&make_mesh), "vertices"_a, "triangles"_a)
      .def_property_readonly("vertices", &vertices_of, "(n, 3) float64 array (a copy)")
      .def_property_readonly("triangles", &triangles_of, "(m, 3) int64 array (a copy)")
      .def("__repr__", [](const TriangleMesh& mesh) {
        return "<graspkit.Mesh " + std::to_string(mesh.vertices.size()) + " vertices, " +
               std::to_string(mesh.triangles.size()) + " triangles>";
      });

  m.def(
      "read_mesh",
      [](const std::string& path, const std::string& units) {
        py::gil_scoped_release release;
        return app::MeshInput{path, units}.load().mesh;
      },
      "path"_a, "units"_a = "m", "Reads a mesh file (OBJ, OFF, PLY, STL, and assimp's formats) into metres.");

  m.def(
      "write_mesh", [](const std::string& path, const TriangleMesh& mesh) { io::write_mesh(path, mesh); },
      "path"_a, "mesh"_a,
      "Writes a mesh as the extension says (.off, .obj, .ply, .stl), every double exactly.");

  m.def(
      "repair",
      [](const TriangleMesh& mesh, std::size_t max_hole_edges, bool keep_largest,
         bool resolve_self_intersections) {
        app::RepairJob job;
        job.repair.max_hole_edges = max_hole_edges;
        job.repair.keep_largest_component = keep_largest;
        job.resolve_self_intersections = resolve_self_intersections;
        app::RepairOutcome out;
        {
          py::gil_scoped_release release;
          out = app::repair(mesh, job);
        }
        return py::make_tuple(out.mesh, to_python(out.changed));
      },
      "mesh"_a, "max_hole_edges"_a = geometry::RepairOptions().max_hole_edges, "keep_largest"_a = false,
      "resolve_self_intersections"_a = false,
      "Repairs a mesh as `graspkit repair` does: (repaired mesh, the dict `changed` of `repair --json`).");

  m.def(
      "inspect", [](const TriangleMesh& mesh) { return to_python(app::mesh_report(mesh)); }, "mesh"_a,
      "Validity, mass properties and principal axes: the keys of `graspkit inspect --json`.");
}

// The module's the exact split.
void bind_decompositions(py::module_& m) {
  using namespace graspkit;
  m.def(
      "split",
      [](const TriangleMesh& mesh, const py::object& point, const py::object& normal) {
        const geometry::Plane plane{vec3(point, "point"), vec3(normal, "normal")};
        geometry::SplitResult result;
        {
          py::gil_scoped_release release;
          json repaired;
          result = geometry::split(app::cleaned_solid(mesh, repaired), plane);
        }
        return py::make_tuple(result.below.mesh, result.above.mesh);
      },
      "mesh"_a, "point"_a, "normal"_a,
      "Cuts a closed mesh (repaired first as `split` does) by the plane: (below, above), both closed.");

  m.def(
      "decompose",
      [](const TriangleMesh& mesh, int depth, const std::vector<int>& axes) {
        if (axes.empty() || axes.size() > 3) throw Error("axes: give one to three of 0, 1, 2");
        decomposition::DecompositionOptions options;
        options.depth = depth;
        for (int k = 0; k < 3; ++k) {
          const int axis = axes[std::size_t(k) % axes.size()];
          if (axis < 0 || axis > 2) throw Error("axes: give one to three of 0, 1, 2");
          options.axis_order[std::size_t(k)] = axis;
        }
        decomposition::Decomposition tree;
        {
          py::gil_scoped_release release;
          json repaired;
          tree = decomposition::decompose(app::cleaned_solid(mesh, repaired), options);
        }
        py::list out;
        for (const decomposition::Component* c : tree.leaves())
          out.append(py::dict("path"_a = c->path, "mesh"_a = c->mesh, "volume"_a = c->mass.volume,
                              "center_of_mass"_a = to_python(app::json_vector(c->mass.center_of_mass))));
        return out;
      },
      "mesh"_a, "depth"_a = 1, "axes"_a = std::vector<int>{0, 1, 2},
      "The inertial decomposition (Algorithm 2) as `graspkit decompose`: its leaves, each {path, mesh, "
      "volume, "
      "center_of_mass}.");
}

// The module's grasp quality.
void bind_quality(py::module_& m) {
  using namespace graspkit;
  m.def(
      "quality",
      [](const py::object& positions, const py::object& normals, double mu, int cone_edges,
         const py::object& center, const py::object& torque_scale) {
        const auto p = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(positions);
        const auto n = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(normals);
        if (!p || !n || p.ndim() != 2 || n.ndim() != 2 || p.shape(1) != 3 || n.shape(1) != 3 ||
            p.shape(0) != n.shape(0))
          throw Error("positions and normals must be (k, 3) arrays of the same length");
        nlohmann::json set = {{"contacts", nlohmann::json::array()}, {"mu", mu}, {"cone_edges", cone_edges}};
        for (py::ssize_t i = 0; i < p.shape(0); ++i)
          set["contacts"].push_back({{"position", {p.at(i, 0), p.at(i, 1), p.at(i, 2)}},
                                     {"normal", {n.at(i, 0), n.at(i, 1), n.at(i, 2)}}});
        if (!center.is_none()) {
          const geometry::Vec3 c = vec3(center, "center");
          set["center"] = {c.x(), c.y(), c.z()};
        }
        if (!torque_scale.is_none()) set["torque_scale"] = torque_scale.cast<double>();
        const grasp::ContactSet parsed = grasp::parse_contact_sets(set.dump(), {}, false).sets.front();
        grasp::WrenchSpaceEvaluator evaluator;
        return to_python(app::quality_json(parsed, evaluator));
      },
      "positions"_a, "normals"_a, "mu"_a = 0.5, "cone_edges"_a = 8, "center"_a = py::none(),
      "torque_scale"_a = py::none(),
      "Force closure and Ferrari-Canny epsilon of point contacts (outward normals), as `graspkit quality`.");
}

// The module's planning and the convex decomposition.
void bind_planning(py::module_& m) {
  using namespace graspkit;
  m.def(
      "plan",
      [](const TriangleMesh& mesh, const std::string& hand, const py::object& env, std::uint64_t seed,
         int count, const py::object& robot, const py::object& base, int threads, double mu, int cone_edges,
         const std::string& contact, std::optional<std::size_t> patience, double hand_scale, double height,
         const std::vector<std::string>& package_paths, const std::string& hand_config,
         const std::string& physics, double density, const std::string& mjcf) {
        app::PlanJob job =
            plan_job(hand, env, seed, count, robot, base, threads, mu, cone_edges, contact, patience,
                     hand_scale, height, package_paths, hand_config, physics, density, mjcf);
        job.mesh = mesh;
        json out;
        {
          py::gil_scoped_release release;
          out = app::run_plan(job);
        }
        return to_python(out);
      },
      "mesh"_a, "hand"_a = "barrett", "env"_a = py::tuple(), "seed"_a = 1, "count"_a = 10,
      "robot"_a = py::none(), "base"_a = py::none(), "threads"_a = 0, "mu"_a = 0.5, "cone_edges"_a = 8,
      "contact"_a = "auto", "patience"_a = py::none(), "hand_scale"_a = 1.0, "height"_a = 0.0,
      "package_paths"_a = std::vector<std::string>(), "hand_config"_a = "", "physics"_a = "",
      "density"_a = 500.0, "mjcf"_a = "",
      "Plans grasps (Algorithm 1): the dict of `graspkit plan --json`, poses as (4, 4) arrays; "
      "physics=\"report\" or "
      "\"filter\" tests them in MuJoCo (SPEC 15). The GIL is released.");

  m.def(
      "decompose_convex",
      [](const TriangleMesh& mesh, double max_concavity, int max_parts, int threads) {
        decomposition::ConvexDecomposition result;
        {
          py::gil_scoped_release release;
          json repaired;
          decomposition::ConvexDecompositionOptions options;
          options.max_concavity = max_concavity;
          options.max_parts = max_parts;
          options.threads = threads;
          result = decomposition::convex_decomposition(app::cleaned_solid(mesh, repaired), options);
        }
        py::list parts;
        for (const auto& part : result.parts) parts.append(part.hull);
        py::dict out;
        out["parts"] = parts;
        out["max_concavity"] = result.max_concavity;
        out["concavity_bound"] = result.bound;
        return out;
      },
      "mesh"_a, "max_concavity"_a = 0.0, "max_parts"_a = 64, "threads"_a = 0,
      "Convex parts holding the mesh's surface, as `graspkit decompose --convex`: {parts: [Mesh], "
      "max_concavity, concavity_bound} (metres; the bound 1% of the diagonal unless given; threads 0: one "
      "per core, the same parts for any).");
}

// The module's the hand-over.
void bind_handover(py::module_& m) {
  using namespace graspkit;
  m.def(
      "handover",
      [](const TriangleMesh& mesh, const std::vector<std::string>& robots, const py::object& bases,
         const py::object& env, std::uint64_t seed, int count, int threads, const std::string& strategy,
         int max_tries, int depth, double clearance, double height) {
        if (robots.size() != 2) throw Error("robots: give two, e.g. (\"ur5e\", \"human\")");
        app::HandoverJob job;
        job.mesh = mesh;
        job.robots = robots[0] + "," + robots[1];
        if (!bases.is_none()) {
          const auto list = bases.cast<std::vector<py::object>>();
          if (list.size() != 2) throw Error("bases: give two (x, y, z, yaw)");
          job.bases = base_text(list[0]) + ";" + base_text(list[1]);
        }
        add_environment(env, job.environment, job.environment_meshes);
        job.search = search(seed, count, threads, 0.5, 8, "auto", std::nullopt);
        job.strategy = strategy;
        job.max_tries = max_tries;
        job.depth = depth;
        job.clearance = clearance;
        job.height = height;
        json out;
        {
          py::gil_scoped_release release;
          out = app::run_handover(job);
        }
        return to_python(out);
      },
      "mesh"_a, "robots"_a = std::vector<std::string>{"ur5e", "ur5e"}, "bases"_a = py::none(),
      "env"_a = py::tuple(), "seed"_a = 1, "count"_a = 3, "threads"_a = 0, "strategy"_a = "stepwise",
      "max_tries"_a = 24, "depth"_a = 2, "clearance"_a = 0.01, "height"_a = 0.0,
      "Plans a hand-over (Algorithm 3): the dict of `graspkit handover --json`. The GIL is released.");
}

// The module's batch planning: manifests, items, status files.
// The module's hands: what one is, as loaded and inferred.
void bind_hands(py::module_& m) {
  using namespace graspkit;
  m.def(
      "hand",
      [](const std::string& hand, double scale, const std::vector<std::string>& package_paths,
         const std::string& hand_config) {
        grasp::HandOptions options;
        options.scale = scale;
        options.package_paths = package_paths;
        options.config = hand_config;
        return to_python(app::hand_report(grasp::load_hand(hand, options)));
      },
      "hand"_a, "scale"_a = 1.0, "package_paths"_a = std::vector<std::string>(), "hand_config"_a = "",
      "What a hand is (a shipped name, a JSON or URDF file): the dict of `graspkit hand --json`.");
}

void bind_batch(py::module_& m) {
  using namespace graspkit;
  m.def(
      "read_manifest",
      [](const std::string& manifest) {
        py::list out;
        for (const app::ManifestEntry& e : app::read_manifest(manifest))
          out.append(py::dict("mesh"_a = e.mesh, "path"_a = e.path, "units"_a = e.units));
        return out;
      },
      "manifest"_a, "The entries of a batch manifest: mesh (as written), path (resolved), units.");

  m.def(
      "batch_item",
      [](const std::string& manifest, std::size_t index, const std::string& output, const std::string& hand,
         const py::object& robot, const py::object& robots, const py::object& env, std::uint64_t seed,
         std::optional<int> count, int threads, double mu, int cone_edges, const std::string& contact,
         std::optional<std::size_t> patience, double hand_scale, double height,
         const std::vector<std::string>& package_paths, const std::string& hand_config,
         const std::string& physics, double density, const std::string& mjcf) {
        const std::vector<app::ManifestEntry> entries = app::read_manifest(manifest);
        if (index >= entries.size()) throw Error(manifest + ": no line " + std::to_string(index));
        app::BatchJob job;
        job.output = output;
        job.plan =
            plan_job(hand, env, seed, count.value_or(10), robot, py::none(), threads, mu, cone_edges, contact,
                     patience, hand_scale, height, package_paths, hand_config, physics, density, mjcf);
        if (!robots.is_none()) {  // a hand-over per mesh, as `graspkit batch --robots A,B`
          const auto pair = robots.cast<std::vector<std::string>>();
          if (pair.size() != 2) throw Error("robots: give two, e.g. (\"ur5e\", \"human\")");
          app::hand_over_each(job, pair[0] + "," + pair[1], "", count);
        }
        json line;
        {
          py::gil_scoped_release release;
          line = app::batch_item(job, entries[index], index);
        }
        return to_python(line);
      },
      "manifest"_a, "index"_a, "output"_a, "hand"_a = "barrett", "robot"_a = py::none(),
      "robots"_a = py::none(), "env"_a = py::tuple(), "seed"_a = 1, "count"_a = py::none(), "threads"_a = 0,
      "mu"_a = 0.5, "cone_edges"_a = 8, "contact"_a = "auto", "patience"_a = py::none(), "hand_scale"_a = 1.0,
      "height"_a = 0.0, "package_paths"_a = std::vector<std::string>(), "hand_config"_a = "",
      "physics"_a = "", "density"_a = 500.0, "mjcf"_a = "",
      "Plans one manifest line as `graspkit batch` does (its output file, skipping one that exists), with "
      "plan()'s options, or a hand-over between `robots`; its status line.");
  m.def("append_status", [](const std::string& file, const py::dict& line) {
    app::append_status(file,
                       json::parse(py::module_::import("json").attr("dumps")(line).cast<std::string>()));
  });
  m.def("status_file", &app::status_file, "output"_a, "shard"_a, "shards"_a);
  m.def("export", &app::export_h5, "plan"_a, "h5"_a,
        "Writes a plan's grasps (a plan --json file, a batch's <k>.json) into an HDF5 file in the ACRONYM "
        "layout, "
        "as `graspkit export`.");
}

}  // namespace
}  // namespace graspkit::python

PYBIND11_MODULE(_graspkit, m) {
  using namespace graspkit;
  using namespace graspkit::python;
  m.doc() =
      "graspkit: grasp planning on triangle meshes (the CLI's commands as functions; metres, SPEC "
      "conventions)";
  py::register_exception<Error>(m, "Error");

  bind_meshes(m);
  bind_decompositions(m);
  bind_quality(m);
  bind_planning(m);
  bind_handover(m);
  bind_hands(m);
  bind_batch(m);
}
