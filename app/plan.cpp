#include "grasp_report.h"
#include "jobs.h"
#include "mesh_report.h"
#include "planning_inputs.h"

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

namespace graspkit::app {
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
      std::make_unique<physics::GraspPhysics>(hand, physics_object(object, job.physics.density, threads),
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
  if (!hand.warnings.empty()) out["warnings"] = hand.warnings;
  if (job.robust > 0) report_robust(job, hand, result, surface, environment.obstacles, planner, threads, out);
  std::vector<bool> held;
  if (physics_test) report_physics(job, *physics_test, result, threads, physics_setup_ms, out, held);

  if (!job.scene.empty()) {
    write_plan_scene(job, hand, robot ? &*robot : nullptr, result, surface.mesh(), env, planner.wrench.mu,
                     held);
    out["scene"] = job.scene;
  }

  std::ostringstream text;
  for (const std::string& w : hand.warnings) text << "warning: " << w << "\n";
  text << hand.name << (robot ? " on " + robot->name : "") << ": " << result.grasps.size()
       << " force-closure grasps from " << s.candidates << " candidates in " << time_ms << " ms\n";
  for (std::size_t i = 0; i < result.grasps.size(); ++i)
    text << "  " << i << ": epsilon " << result.grasps[i].quality.epsilon << ", "
         << result.grasps[i].contacts.size() << " contacts, " << result.grasps[i].posture << "\n";
  if (text_out) *text_out = text.str();
  return out;
}

}  // namespace graspkit::app
