// The paper's Table I, whole: its bottle (80 facets) and glass (about 2,750 facets) handed over between two
// UR5e arms with Barrett hands standing 0.45 m either side of the object (Algorithm 3, stepwise) — cut time,
// grasp time and total — beside the paper's figures (6.11 s / 42.86 s / 48.97 s and 21.54 s / 301.2 s /
// 322.74 s on a 500 MHz SunBlade), the cut by the three inertial planes of Fig. 6, and, as the baseline in
// the same process, one Barrett plan of the whole object without arms. The counters cut_ms and grasp_ms are
// per hand-over; paper_over_graspkit is the speed-up over the paper's total (a ratio, though Google Benchmark
// prints rates with "/s").
#include <graspkit/common/parallel_for.h>
#include <graspkit/decomposition/inertial_decomposition.h>
#include <graspkit/grasp/descriptions/robot_loading.h>
#include <graspkit/grasp/planning/interactive_planner.h>

#include "support/mesh_generators.h"

#include <benchmark/benchmark.h>

namespace {

using namespace graspkit;
using geometry::TriangleMesh;

const TriangleMesh& object(int which) {
  static const TriangleMesh bottle = testing::paper_bottle();
  static const TriangleMesh glass = testing::glass(32, 20);
  return which == 0 ? bottle : glass;
}
constexpr double kPaperCutSeconds[2] = {6.11, 21.54};
constexpr double kPaperTotalSeconds[2] = {48.97, 322.74};

// One cut per inertial axis of the whole object, each giving two parts (the paper's Fig. 6).
void BM_TableI_cut_by_three_inertial_planes(benchmark::State& state) {
  const int which = int(state.range(0));
  const auto root = decomposition::whole_object(object(which));
  for (auto _ : state)
    for (int axis = 0; axis < 3; ++axis) benchmark::DoNotOptimize(decomposition::cut_in_two(root, axis));
  state.counters["facets"] = double(object(which).triangles.size());
  state.counters["paper_over_graspkit"] =
      benchmark::Counter(kPaperCutSeconds[which], benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TableI_cut_by_three_inertial_planes)
    ->ArgName("glass")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond);

struct Scene {
  geometry::SurfaceQueries surface;
  grasp::RobotModel first = grasp::load_robot("ur5e"), second = grasp::load_robot("ur5e");
  grasp::WrenchSpaceOptions wrench;
  explicit Scene(const TriangleMesh& mesh) : surface(mesh) {
    first.base = grasp::facing_base(first, surface.bounds(), -1);
    second.base = grasp::facing_base(second, surface.bounds(), 1);
    wrench = grasp::default_wrench_options(mesh, geometry::mass_properties(mesh).center_of_mass);
  }
};

// What both benchmarks run on, so that the hand-over and its single-hand baseline are measured alike: the
// bottle (0) or the glass (1), on one thread (1) or one per core (0).
void objects_and_threads(benchmark::internal::Benchmark* b) {
  b->ArgNames({"glass", "threads"})->Args({0, 0})->Args({1, 0})->Args({0, 1})->Args({1, 1});
}

// The hand-over as `graspkit handover OBJECT --robots ur5e,ur5e` plans it, the threads started once (the
// second argument: 1 thread, or 0: one per core).
void BM_TableI_handover(benchmark::State& state) {
  const int which = int(state.range(0));
  const Scene scene(object(which));
  ParallelFor pool(int(state.range(1)));
  grasp::HandoverOptions options;
  options.planner.wrench = scene.wrench;
  options.planner.count = 3;
  options.planner.pool = &pool;
  double cut = 0, grasp_time = 0;
  int found = 0;
  for (auto _ : state) {
    const grasp::HandoverResult r =
        grasp::plan_handover(scene.first, scene.second, scene.surface, {}, options);
    cut += r.time_cut_ms;
    grasp_time += r.time_grasp_ms;
    found += r.found;
  }
  const double n = double(state.iterations());
  state.counters["cut_ms"] = cut / n;
  state.counters["grasp_ms"] = grasp_time / n;
  state.counters["found"] = found / n;
  state.counters["paper_over_graspkit"] =
      benchmark::Counter(kPaperTotalSeconds[which], benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TableI_handover)->Apply(objects_and_threads)->Unit(benchmark::kMillisecond)->UseRealTime();

// Baseline: one Barrett plan of the whole object, no arm, as many threads.
void BM_Baseline_single_hand_plan(benchmark::State& state) {
  const int which = int(state.range(0));
  const Scene scene(object(which));
  ParallelFor pool(int(state.range(1)));
  grasp::PlannerOptions options;
  options.wrench = scene.wrench;
  options.pool = &pool;
  const grasp::GraspTarget target = grasp::GraspTarget::of(scene.surface);
  for (auto _ : state)
    benchmark::DoNotOptimize(grasp::plan_grasps(scene.first.hand, target, {}, options).grasps.data());
}
BENCHMARK(BM_Baseline_single_hand_plan)
    ->Apply(objects_and_threads)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
