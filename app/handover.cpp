#include "grasp_report.h"
#include "jobs.h"
#include "mesh_report.h"
#include "planning_inputs.h"

#include <graspkit/common/error.h>
#include <graspkit/common/parallel_for.h>
#include <graspkit/grasp/planning/interactive_planner.h>
#include <graspkit/io/scene_writer.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <sstream>

namespace graspkit::app {
namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, separator)) out.push_back(item);
  return out;
}

json component_json(const grasp::HandoverComponent& c) {
  json planes = json::array();
  for (const geometry::Plane& p : c.region)
    planes.push_back({{"point", json_vector(p.point)}, {"normal", json_vector(p.normal)}});
  return {{"path", c.path}, {"planes", planes}, {"volume", c.volume}, {"triangles", c.triangles}};
}

// The transfer test (SPEC §15): both hands squeeze, robot 0 (the giver) opens while the object is pulled
// along −z, robot 1 (the receiver) alone holds through the six loads.
void report_transfer(const HandoverJob& job, const std::vector<grasp::RobotModel>& robots,
                     const grasp::HandoverResult& result, const geometry::TriangleMesh& solid,
                     const grasp::PlannerOptions& planner, ParallelFor& threads, json& out) {
  const auto start = std::chrono::steady_clock::now();
  const physics::PhysicsOptions options = job.physics.options(planner);
  const physics::ObjectBody object = physics_object(solid, job.physics.density, threads);
  std::vector<physics::PlacedHand> hands;
  for (int r = 0; r < 2; ++r)
    hands.push_back({&robots[r].hand, result.grasps[r].hand_pose, result.grasps[r].joints,
                     result.grasps[r].posture, soft_contacts(robots[r].hand, planner),
                     "robot" + std::to_string(r) + "_"});
  const physics::Scene scene = physics::physics_scene(object, hands, options, true);
  const physics::PhysicsVerdict verdict = physics::run_protocol(scene, options, true, &threads);
  if (!job.physics.mjcf.empty()) write_scene_file(job.physics.mjcf, "handover.xml", scene.xml);
  json transfer = verdict_json(verdict);
  transfer["transfer_held"] = transfer["held"];
  transfer.erase("held");
  out["pair"]["physics"] = transfer;
  out["physics"] = physics_summary(
      object, options,
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
}

// The page of `--scene`: the object, the environment, and both robots holding it when a pair was found.
void write_handover_scene(const HandoverJob& job, const std::vector<grasp::RobotModel>& robots,
                          const grasp::HandoverResult& result, const geometry::TriangleMesh& object,
                          const std::vector<geometry::TriangleMesh>& env, double mu) {
  std::vector<io::SceneGroup> groups = object_and_environment(object, env);
  const std::array<float, 3> colors[2] = {{0.3f, 0.4f, 0.8f}, {0.3f, 0.7f, 0.4f}};
  if (result.found)
    for (int r = 0; r < 2; ++r)
      append_grasp_groups(robots[r].hand, result.grasps[r], &robots[r], "robot" + std::to_string(r) + "_",
                          colors[r], groups);
  io::SceneNotes notes{
      "graspkit handover: " +
          (job.input.path.empty() ? std::string("object")
                                  : std::filesystem::path(job.input.path).filename().string()) +
          ", " + robots[0].name + " and " + robots[1].name,
      {},
      mu};
  if (result.found)
    for (int r = 0; r < 2; ++r)
      notes.grasps.push_back(scene_grasp("robot " + std::to_string(r) + " (" + robots[r].name + ")",
                                         "robot" + std::to_string(r) + "_", result.grasps[r]));
  io::write_scene(job.scene, groups, notes);
}

std::string handover_text(const std::vector<grasp::RobotModel>& robots, const grasp::HandoverResult& result,
                          double time_ms) {
  std::ostringstream text;
  if (result.found) {
    text << "hand-over: " << robots[0].name << " on component " << result.components[result.component[0]].path
         << " (epsilon " << result.grasps[0].quality.epsilon << "), " << robots[1].name << " on "
         << result.components[result.component[1]].path << " (epsilon " << result.grasps[1].quality.epsilon
         << "); both " << result.both.epsilon << ", robots " << 1000 * result.clearance << " mm apart\n";
  } else {
    text << "no pair of grasps found in " << result.tries << " tries\n";
  }
  text << result.tries << " tries, " << result.statistics.candidates << " candidates, cut "
       << result.time_cut_ms << " ms, grasps " << result.time_grasp_ms << " ms, total " << time_ms << " ms\n";
  return text.str();
}

}  // namespace

json run_handover(const HandoverJob& job, std::string* text_out) {
  const std::vector<std::string> specs = split(job.robots, ',');
  if (specs.size() != 2) throw Error("--robots takes two robots: A[:HAND],B[:HAND]");
  std::vector<grasp::RobotModel> robots;
  for (const std::string& spec : specs) robots.push_back(load_robot_spec(spec, job.height, job.descriptions));
  ParallelFor threads(job.search.threads);  // started with the I/O, outside the planning's time
  json repaired, ignored;
  geometry::TriangleMesh object = cleaned_solid(job.mesh ? *job.mesh : job.input.load().mesh, repaired);
  std::vector<geometry::TriangleMesh> env = job.environment.load();
  for (const geometry::TriangleMesh& m : job.environment_meshes) env.push_back(cleaned_solid(m, ignored));
  std::vector<grasp::Pose> bases;
  if (!job.bases.empty()) {
    for (const std::string& b : split(job.bases, ';')) bases.push_back(parse_base(b));
    if (bases.size() != 2) throw Error("--bases takes two poses: x,y,z,yaw;x,y,z,yaw");
  }

  const auto start = std::chrono::steady_clock::now();
  grasp::HandoverOptions handover;
  // The whole solid's centre and torque scale; a hand-over's patience unless one is given.
  handover.planner = job.search.planner(object, threads, grasp::handover_planner_defaults());
  handover.strategy =
      job.strategy == "complete" ? grasp::HandoverStrategy::complete : grasp::HandoverStrategy::stepwise;
  handover.max_tries = job.max_tries;
  handover.depth = job.depth;
  handover.clearance = job.clearance;
  const geometry::SurfaceQueries surface(std::move(object));
  const Environment environment(env);
  for (int r = 0; r < 2; ++r)
    robots[r].base = bases.empty() ? grasp::facing_base(robots[r], surface.bounds(), 2 * r - 1) : bases[r];
  grasp::HandoverResult result;
  try {
    result = grasp::plan_handover(robots[0], robots[1], surface, environment.obstacles, handover);
  } catch (const Error& e) {
    throw Error(job.input.path + ": " + e.what());
  }
  const double time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  json grasps = json::array();
  json components = json::array();
  for (const grasp::HandoverComponent& c : result.components) components.push_back(component_json(c));
  if (result.found)
    for (int r = 0; r < 2; ++r) {
      json g = grasp_json(robots[r].hand, result.grasps[r], false, &robots[r]);
      g["component"] = result.component[r];
      grasps.push_back(g);
    }
  json out = {{"status", result.found ? "ok" : "no_pair"},
              {"strategy", grasp::to_string(handover.strategy)},
              {"robots", {robots[0].name, robots[1].name}},
              {"grasps", grasps},
              {"components", components},
              {"pair", result.found ? json{{"clearance", result.clearance},
                                           {"epsilon_both", result.both.epsilon},
                                           {"force_closure_both", result.both.force_closure}}
                                    : json(nullptr)},
              {"tries", result.tries},
              {"candidates", result.statistics.candidates},
              {"rejected", rejected_json(result.statistics)},
              {"time_cut_ms", result.time_cut_ms},
              {"time_grasp_ms", result.time_grasp_ms},
              {"time_ms", time_ms},
              {"repaired", repaired}};
  if (job.physics.on() && result.found)
    report_transfer(job, robots, result, surface.mesh(), handover.planner, threads, out);

  if (!job.scene.empty()) {
    write_handover_scene(job, robots, result, surface.mesh(), env, handover.planner.wrench.mu);
    out["scene"] = job.scene;
  }

  if (text_out) *text_out = handover_text(robots, result, time_ms);
  return out;
}

}  // namespace graspkit::app
