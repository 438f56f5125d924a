#include "commands.h"
#include "mesh_report.h"

#include <graspkit/common/error.h>
#include <graspkit/common/parallel_for.h>
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/grasp_planner.h>
#include <graspkit/io/scene_writer.h>

#include <chrono>
#include <optional>
#include <memory>
#include <sstream>

namespace graspkit::cli {
namespace {

using nlohmann::json;

json pose_json(const grasp::Pose& pose) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({pose(r, 0), pose(r, 1), pose(r, 2), pose(r, 3)});
  return rows;
}

json grasp_json(const grasp::HandModel& hand, const grasp::PlannedGrasp& g, bool volume) {
  json joints = json::object();
  for (std::size_t k = 0; k < hand.joints.size(); ++k) joints[hand.joints[k].name] = g.joints[k];
  json contacts = json::array();
  for (const grasp::FingerContact& c : g.contacts) {
    json contact = {{"position", json_vector(c.contact.position)},
                    {"normal", json_vector(c.contact.normal)},
                    {"finger", hand.fingers[c.finger].name}};
    if (c.link >= 0) contact["link"] = hand.links[c.link].name;
    contacts.push_back(contact);
  }
  json out = {{"quality", g.quality.epsilon}, {"force_closure", g.quality.force_closure},
              {"hand_pose", pose_json(g.hand_pose)}, {"joints", joints},
              {"posture", g.posture},               {"approach", json_vector(g.approach)},
              {"contacts", contacts}};
  if (volume) out["volume"] = g.quality.volume;
  return out;
}

}  // namespace

void add_plan_command(CLI::App& app) {
  struct Options {
    MeshInput input;
    std::string hand = "barrett";
    double hand_scale = 1.0;
    std::vector<std::string> env;
    std::string env_units = "m";
    std::uint64_t seed = 1;
    int count = 10;
    std::size_t max_candidates = 0;
    int threads = 0;
    std::optional<std::size_t> patience;
    bool exhaustive = false;
    bool volumes = false;
    std::string scene;
    double mu = 0.5;
    int cone_edges = 8;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("plan", "plan grasps of one hand on an object (paper Algorithm 1)");
  add_mesh_input(*command, options->input, "object mesh (closed; repaired first when it is not)");
  command->add_option("--hand", options->hand, "gripper3, barrett, human, or a hand description file (JSON)")
      ->capture_default_str();
  command->add_option("--hand-scale", options->hand_scale, "scale every length of the hand (human: hand length / 0.19 m)")
      ->capture_default_str();
  command->add_option("--env", options->env, "environment meshes the hand must not enter (a table, a shelf)");
  command->add_option("--env-units", options->env_units, "units of the --env meshes (--units is the object's)")
      ->check(CLI::IsMember({"m", "cm", "mm"}))
      ->capture_default_str();
  command->add_option("--seed", options->seed, "sampling seed")->capture_default_str();
  command->add_option("--count", options->count, "grasps to report, best first")->capture_default_str()->check(CLI::Range(1, 1000000));
  command->add_option("--max-candidates", options->max_candidates, "stop after this many candidates (0: all)");
  command->add_option("--threads", options->threads, "threads evaluating candidates (0: one per core); the plan is the same for any")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  command->add_option("--patience", options->patience,
                      "stop once the best grasp has not improved over this many candidates (default: the hand's, 40; "
                      "gripper3 evaluates all)");
  command->add_flag("--exhaustive", options->exhaustive, "evaluate every candidate of the sampling (no --patience)");
  command->add_flag("--volume", options->volumes, "also report each grasp's wrench-hull volume (the whole 6D hull)");
  command->add_option("--scene", options->scene, "write the object, environment and posed hands (.obj, .glb, .ply)");
  command->add_option("--mu", options->mu, "friction coefficient")->capture_default_str();
  command->add_option("--cone-edges", options->cone_edges, "friction cone edges")->capture_default_str();
  command->add_flag("--json", options->json, "print the result as JSON");
  command->callback([options] {
    const grasp::HandModel hand = grasp::load_hand(options->hand, options->hand_scale);
    ParallelFor threads(options->threads);  // started with the I/O, outside the planning's time
    const io::LoadedMesh loaded = options->input.load();
    json repaired;
    geometry::TriangleMesh object = cleaned_solid(loaded.mesh, repaired);  // moved into the queries below
    std::vector<geometry::TriangleMesh> env;
    for (const std::string& path : options->env) {
      MeshInput input{path, options->env_units};
      json ignored;
      env.push_back(cleaned_solid(input.load().mesh, ignored));
    }

    const auto start = std::chrono::steady_clock::now();
    const geometry::SurfaceQueries surface(std::move(object));
    std::vector<geometry::SurfaceQueries> env_surfaces;
    for (const auto& mesh : env) env_surfaces.emplace_back(mesh);
    grasp::Obstacles obstacles;
    for (const auto& s : env_surfaces) obstacles.meshes.push_back(&s);
    grasp::GraspTarget target;
    try {
      target = grasp::GraspTarget::of(surface);
    } catch (const Error& e) {
      throw Error(options->input.path + ": " + e.what());
    }
    grasp::PlannerOptions planner;
    planner.seed = options->seed;
    planner.count = options->count;
    planner.max_candidates = options->max_candidates;
    planner.pool = &threads;
    planner.volumes = options->volumes;
    planner.patience = options->exhaustive ? std::optional<std::size_t>(0) : options->patience;
    // SPEC §4 defaults from the mesh as read (repair drops only zero-volume pieces).
    planner.wrench = grasp::default_wrench_options(loaded.mesh, geometry::mass_properties(loaded.mesh).center_of_mass);
    planner.wrench.mu = options->mu;
    planner.wrench.cone_edges = options->cone_edges;
    const grasp::PlanResult result = grasp::plan_grasps(hand, target, obstacles, planner);
    const double time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    json grasps = json::array();
    for (const auto& g : result.grasps) grasps.push_back(grasp_json(hand, g, options->volumes));
    const grasp::PlanStatistics& s = result.statistics;
    json out = {{"hand", hand.name},
                {"grasps", grasps},
                {"candidates", s.candidates},
                {"rejected", {{"kinematics", s.kinematic_rejects}, {"collision", s.collision_rejects},
                              {"not_force_closure", s.not_force_closure}, {"bounded_below_best", s.pruned}}},
                {"force_closure_candidates", s.force_closure},
                {"time_ms", time_ms},
                {"repaired", repaired}};

    if (!options->scene.empty()) {
      std::vector<io::SceneGroup> groups{{"object", surface.mesh(), {0.8f, 0.6f, 0.3f}}};
      for (std::size_t k = 0; k < env.size(); ++k) groups.push_back({"env" + std::to_string(k), env[k], {0.5f, 0.5f, 0.5f}});
      for (std::size_t i = 0; i < result.grasps.size(); ++i) {
        const auto poses = hand.link_poses(result.grasps[i].hand_pose, result.grasps[i].joints);
        for (std::size_t l = 0; l < hand.links.size(); ++l)
          groups.push_back({"grasp" + std::to_string(i) + "_" + hand.links[l].name,
                            grasp::posed_link_mesh(hand.links[l], poses[l]), {0.3f, 0.4f, 0.8f}});
      }
      io::write_scene(options->scene, groups);
      out["scene"] = options->scene;
    }

    std::ostringstream text;
    text << hand.name << ": " << result.grasps.size() << " force-closure grasps from " << s.candidates
         << " candidates in " << time_ms << " ms\n";
    for (std::size_t i = 0; i < result.grasps.size(); ++i)
      text << "  " << i << ": epsilon " << result.grasps[i].quality.epsilon << ", " << result.grasps[i].contacts.size()
           << " contacts, " << result.grasps[i].posture << "\n";
    print_result(out, options->json, text.str());
  });
}

}  // namespace graspkit::cli
