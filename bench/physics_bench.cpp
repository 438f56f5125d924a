// The physics test (SPEC §15): one grasp's six trials in MuJoCo beside one plan of the same object and hand
// (what the test adds to a plan), and the convex decomposition of the scanned mug beside the plane split it
// is built on. V-HACD 4's figures on the same mug, measured by ../shared/checks/check_physics.py, are in the
// README.
#include <graspkit/decomposition/convex_decomposition.h>
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/geometry/mesh_repair.h>
#include <graspkit/geometry/plane_split.h>
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/grasp/planning/grasp_planner.h>
#include <graspkit/io/mesh_reader.h>
#include <graspkit/physics/grasp_physics.h>

#include "support/test_paths.h"

#include <benchmark/benchmark.h>

#include <map>

namespace {

using namespace graspkit;

const geometry::TriangleMesh& scan(const std::string& name) {
  static std::map<std::string, geometry::TriangleMesh> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    geometry::RepairReport report;
    it = cache.emplace(name, geometry::repair_mesh(io::read_mesh(testing::data_path(name)).mesh, {}, report))
             .first;
  }
  return it->second;
}

// The bottle, the Barrett hand and its plan: what each benchmark below starts from.
struct BottlePlan {
  geometry::SurfaceQueries surface{scan("ycb_006_mustard_bottle.obj")};
  grasp::HandModel hand = grasp::load_hand("barrett");
  grasp::GraspTarget target = grasp::GraspTarget::of(surface);
  grasp::PlannerOptions options;
  BottlePlan() {
    options.count = 5;
    options.threads = 1;
    options.wrench = grasp::default_wrench_options(surface.mesh(),
                                                   geometry::mass_properties(surface.mesh()).center_of_mass);
  }
  grasp::PlanResult plan() const { return grasp::plan_grasps(hand, target, {}, options); }
};

const BottlePlan& bottle() {
  static const BottlePlan plan;
  return plan;
}

void BM_Plan_Bottle_Barrett(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(bottle().plan());
}
BENCHMARK(BM_Plan_Bottle_Barrett)->Unit(benchmark::kMillisecond);

// One grasp's squeeze and six loads (one thread), the scene compiled each time.
void BM_PhysicsTest_Bottle_Barrett_OneGrasp(benchmark::State& state) {
  const grasp::PlanResult planned = bottle().plan();
  const physics::GraspPhysics test(
      bottle().hand,
      physics::object_body(bottle().surface.mesh(),
                           decomposition::convex_decomposition(bottle().surface.mesh()), 500),
      {}, false);
  for (auto _ : state)
    benchmark::DoNotOptimize(physics::run_protocol(test.scene(planned.grasps.at(0)), test.options()));
}
BENCHMARK(BM_PhysicsTest_Bottle_Barrett_OneGrasp)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ConvexDecomposition_Mug(benchmark::State& state) {
  const geometry::TriangleMesh& mug = scan("ycb_025_mug.obj");
  decomposition::ConvexDecomposition d;
  for (auto _ : state) benchmark::DoNotOptimize(d = decomposition::convex_decomposition(mug));
  state.counters["parts"] = double(d.parts.size());
  state.counters["concavity_percent_of_diagonal"] =
      100 * d.max_concavity / geometry::bounding_box(mug).diagonal();
}
BENCHMARK(BM_ConvexDecomposition_Mug)->Unit(benchmark::kMillisecond)->Iterations(2);

// The baseline in the same process: one exact cut of the same mug through its middle.
void BM_Split_Mug(benchmark::State& state) {
  const geometry::TriangleMesh& mug = scan("ycb_025_mug.obj");
  const geometry::Plane plane{geometry::bounding_box(mug).center(), {0, 0, 1}};
  for (auto _ : state) benchmark::DoNotOptimize(geometry::split(mug, plane));
}
BENCHMARK(BM_Split_Mug)->Unit(benchmark::kMillisecond);

}  // namespace
