#include "commands.h"
#include "grasp_report.h"
#include "jobs.h"
#include "mesh_report.h"
#include "planning_options.h"

#include <graspkit/common/error.h>
#include <graspkit/common/parallel_for.h>
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/grasp/planning/grasp_planner.h>
#include <graspkit/grasp/planning/robust_quality.h>
#include <graspkit/grasp/robots/robot_reach.h>
#include <graspkit/io/scene_writer.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

namespace graspkit::cli {
namespace {

// The returned grasps' verdicts into their JSON, their scenes into --mjcf's directory, the answer's
// `physics`.
void report_physics(const PlanJob& job, const physics::GraspPhysics& test, const grasp::PlanResult& result,
                    ParallelFor& threads, double setup_ms, json& out, std::vector<bool>& held) {
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < result.grasps.size(); ++i) {
    const physics::PhysicsVerdict verdict = test.test(result.grasps[i], &threads);
    out["grasps"][i]["physics"] = verdict_json(verdict);
    held.push_back(verdict.held);
    if (!job.physics.mjcf.empty())
      write_scene_file(job.physics.mjcf, "grasp" + std::to_string(i) + ".xml",
                       test.scene(result.grasps[i]).xml);
  }
  const double ms =
      setup_ms + std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  out["physics"] = physics_summary(test.object(), test.options(), ms);
}

// Each returned grasp's robust quality (--robust N): its force closure and ε under pose and friction noise.
void report_robust(const PlanJob& job, const grasp::HandModel& hand, const grasp::PlanResult& result,
                   const geometry::SurfaceQueries& surface, const grasp::Obstacles& obstacles,
                   const grasp::PlannerOptions& planner, ParallelFor& threads, json& out) {
  grasp::CollisionWorld world;
  world.object = &surface;
  world.obstacles = obstacles;
  world.object_tolerance = planner.object_tolerance;
  world.obstacle_tolerance = planner.obstacle_tolerance;
  grasp::RobustOptions options;
  options.samples = job.robust;
  options.seed = job.search.seed;
  for (std::size_t i = 0; i < result.grasps.size(); ++i) {
    const grasp::RobustQuality q =
        grasp::robust_quality(hand, result.grasps[i], world, planner, options, i, &threads);
    out["grasps"][i]["robust"] = {{"samples", q.samples},
                                  {"p_force_closure", q.p_force_closure},
                                  {"epsilon_mean", q.epsilon_mean},
                                  {"epsilon_p10", q.epsilon_p10}};
  }
}

// The physics test of the plan's grasps (none without --physics): the object decomposed before the planning's
// time starts, `setup_ms` what that took.
std::unique_ptr<physics::GraspPhysics> physics_of(const PlanJob& job, const grasp::HandModel& hand,
                                                  const geometry::TriangleMesh& object, ParallelFor& threads,
                                                  double& setup_ms) {
  if (!job.physics.on()) return nullptr;
  const auto start = std::chrono::steady_clock::now();
  const grasp::PlannerOptions settings = job.search.planner(object, threads);
  auto test =
      std::make_unique<physics::GraspPhysics>(hand, physics_object(object, job.physics.density),
                                              job.physics.options(settings), soft_contacts(hand, settings));
  setup_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return test;
}

// The page (or scene file) of --scene: the object, the environment, each grasp's hand, labelled with its
// verdict when the physics test ran.
void write_plan_scene(const PlanJob& job, const grasp::HandModel& hand, const grasp::RobotModel* robot,
                      const grasp::PlanResult& result, const geometry::TriangleMesh& object,
                      const std::vector<geometry::TriangleMesh>& env, double mu,
                      const std::vector<bool>& held) {
  std::vector<io::SceneGroup> groups = object_and_environment(object, env);
  for (std::size_t i = 0; i < result.grasps.size(); ++i)
    append_grasp_groups(hand, result.grasps[i], robot, "grasp" + std::to_string(i) + "_", {0.3f, 0.4f, 0.8f},
                        groups);
  io::SceneNotes notes{
      "graspkit plan: " +
          (job.input.path.empty() ? std::string("object")
                                  : std::filesystem::path(job.input.path).filename().string()) +
          ", " + hand.name + (robot ? " on " + robot->name : ""),
      {},
      mu};
  for (std::size_t i = 0; i < result.grasps.size(); ++i) {
    const std::string verdict = i < held.size() ? held[i] ? " (holds)" : " (slips)" : "";
    notes.grasps.push_back(scene_grasp("grasp " + std::to_string(i) + verdict,
                                       "grasp" + std::to_string(i) + "_", result.grasps[i]));
  }
  io::write_scene(job.scene, groups, notes);
}

}  // namespace

json run_plan(const PlanJob& job, std::string* text_out) {
  json ignored;
  std::optional<grasp::RobotModel> robot;
  if (!job.robot.empty()) robot = load_robot_spec(job.robot, job.height, job.descriptions);
  const grasp::HandModel hand = robot ? robot->hand
                                      : grasp::load_hand(job.hand.empty() ? "barrett" : job.hand,
                                                         job.descriptions.hand(job.hand_scale));
  ParallelFor threads(job.search.threads);  // started with the I/O, outside the planning's time
  json repaired;
  geometry::TriangleMesh object =
      cleaned_solid(job.mesh ? *job.mesh : job.input.load().mesh, repaired);  // moved below
  std::vector<geometry::TriangleMesh> env = job.environment.load();
  for (const geometry::TriangleMesh& m : job.environment_meshes) env.push_back(cleaned_solid(m, ignored));

  double physics_setup_ms = 0;
  const std::unique_ptr<physics::GraspPhysics> physics_test =
      physics_of(job, hand, object, threads, physics_setup_ms);
  const auto start = std::chrono::steady_clock::now();
  grasp::PlannerOptions planner = job.search.planner(object, threads);  // the solid's centre and torque scale
  planner.volumes = job.volumes;
  const geometry::SurfaceQueries surface(std::move(object));
  const Environment environment(env);
  grasp::GraspTarget target;
  try {
    target = grasp::GraspTarget::of(surface);
  } catch (const Error& e) {
    throw Error(job.input.path + ": " + e.what());
  }
  std::optional<grasp::RobotReach> reach;
  if (robot) {
    robot->base = job.base.empty() ? grasp::facing_base(*robot, surface.bounds(), -1) : parse_base(job.base);
    reach.emplace(*robot);
    planner.reachability = &*reach;
  }
  if (physics_test && job.physics.mode == "filter") planner.filter = physics_test.get();
  const grasp::PlanResult result = grasp::plan_grasps(hand, target, environment.obstacles, planner);
  const double time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  json grasps = json::array();
  for (const auto& g : result.grasps)
    grasps.push_back(grasp_json(hand, g, job.volumes, robot ? &*robot : nullptr));
  const grasp::PlanStatistics& s = result.statistics;
  json out = {{"hand", hand.name},
              {"grasps", grasps},
              {"candidates", s.candidates},
              {"rejected", rejected_json(s)},
              {"force_closure_candidates", s.force_closure},
              {"time_ms", time_ms},
              {"repaired", repaired}};
  if (robot) out["robot"] = robot->name;
  if (job.robust > 0) report_robust(job, hand, result, surface, environment.obstacles, planner, threads, out);
  std::vector<bool> held;
  if (physics_test) report_physics(job, *physics_test, result, threads, physics_setup_ms, out, held);

  if (!job.scene.empty()) {
    write_plan_scene(job, hand, robot ? &*robot : nullptr, result, surface.mesh(), env, planner.wrench.mu,
                     held);
    out["scene"] = job.scene;
  }

  std::ostringstream text;
  text << hand.name << (robot ? " on " + robot->name : "") << ": " << result.grasps.size()
       << " force-closure grasps from " << s.candidates << " candidates in " << time_ms << " ms\n";
  for (std::size_t i = 0; i < result.grasps.size(); ++i)
    text << "  " << i << ": epsilon " << result.grasps[i].quality.epsilon << ", "
         << result.grasps[i].contacts.size() << " contacts, " << result.grasps[i].posture << "\n";
  if (text_out) *text_out = text.str();
  return out;
}

void add_plan_command(CLI::App& app) {
  struct Options : PlanJob {
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("plan", "plan grasps of one hand on an object (paper Algorithm 1)");
  add_mesh_input(*command, options->input, "object mesh (closed; repaired first when it is not)");
  auto* hand_option =
      command->add_option("--hand", options->hand,
                          "gripper3, barrett (the default), human, or a hand file: JSON, or URDF "
                          "(FILE.urdf, FILE.urdf#LINK for the subtree at LINK)");
  command
      ->add_option("--hand-scale", options->hand_scale,
                   "scale every length of the hand (human: hand length / 0.19 m)")
      ->capture_default_str();
  auto* robot_option =
      command->add_option("--robot", options->robot,
                          "plan for the hand on this arm: ur5e, panda, human or a robot file (JSON, "
                          "URDF), with :HAND for another hand than its own (the arm must reach each grasp)");
  robot_option->excludes(hand_option);
  command
      ->add_option("--base", options->base,
                   "where the robot stands: x,y,z,yaw (default: facing the object from -x)")
      ->needs(robot_option);
  command->add_option("--height", options->height, "body height of a human robot (m; default 1.75)")
      ->needs(robot_option);
  options->environment.add_to(*command);
  options->descriptions.add_to(*command);
  options->search.add_to(*command, "grasps to report, best first");
  options->physics.add_to(*command, true);
  command
      ->add_option("--robust", options->robust,
                   "robust quality of each grasp from N samples of hand pose (5 mm, 0.05 rad) and friction "
                   "(0.1) noise")
      ->check(CLI::Range(0, 100000));
  command->add_flag("--volume", options->volumes,
                    "also report each grasp's wrench-hull volume (the whole 6D hull)");
  command->add_option("--scene", options->scene,
                      "write the object, environment and posed hands (.obj, .glb, .ply, or .html: a page "
                      "that opens in a browser)");
  command->add_flag("--json", options->json, "print the result as JSON");
  command->callback([options] {
    std::string text;
    const json out = run_plan(*options, &text);
    print_result(out, options->json, text);
  });
}

}  // namespace graspkit::cli
