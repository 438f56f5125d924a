// The paper's Table I, cut time: its bottle (80 facets) and glass (about 2,750 facets) decomposed by the planes
// through the centre of mass normal to the inertial axes. The paper took 6.11 s and 21.54 s on a 500 MHz
// SunBlade; the counter paper_over_graspkit is graspkit's speed-up over those figures (a ratio, though Google
// Benchmark prints rates with "/s"). The grasp times come with the planner.
#include <graspkit/decomposition/inertial_decomposition.h>

#include "support/mesh_generators.h"

#include <benchmark/benchmark.h>

namespace {

using graspkit::geometry::TriangleMesh;

const TriangleMesh& object(int which) {
  static const TriangleMesh bottle = graspkit::testing::paper_bottle();
  static const TriangleMesh glass = graspkit::testing::glass(32, 20);
  return which == 0 ? bottle : glass;
}
constexpr double kPaperCutSeconds[2] = {6.11, 21.54};

// One cut per inertial axis of the whole object, each giving two parts (the paper's Fig. 6).
void BM_TableI_cut_by_three_inertial_planes(benchmark::State& state) {
  const int which = int(state.range(0));
  const auto root = graspkit::decomposition::whole_object(object(which));
  for (auto _ : state)
    for (int axis = 0; axis < 3; ++axis) benchmark::DoNotOptimize(graspkit::decomposition::cut_in_two(root, axis));
  state.counters["facets"] = double(object(which).triangles.size());
  state.counters["paper_over_graspkit"] =
      benchmark::Counter(kPaperCutSeconds[which], benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TableI_cut_by_three_inertial_planes)->ArgName("glass")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
