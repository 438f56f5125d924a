// Grasp planning on a 16k-triangle scan (the bleach bottle) on a table: candidates per second for each hand
// (Algorithm 1 with every filter, every candidate of the sampling; the queries' structures built once), the
// paper's two objects with the Barrett hand, the hand's approach and one finger's contact solve, and, as the
// baseline in the same process, one closest-point query and one 3-contact hull (what a candidate is made of).
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/grasp/planning/grasp_planner.h>
#include <graspkit/io/mesh_reader.h>

#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

using namespace graspkit;
using geometry::Vec3;

// The bottle standing on a table 2 cm thick reaching 0.3 m beyond it, as the acceptance check sets it up.
geometry::TriangleMesh table_under(const geometry::TriangleMesh& object) {
  const geometry::BoundingBox box = geometry::bounding_box(object);
  const Vec3 size = box.max - box.min + Vec3(0.6, 0.6, 0);
  return testing::translated(testing::box(size.x(), size.y(), 0.02),
                             Vec3(box.min.x() - 0.3, box.min.y() - 0.3, box.min.z() - 0.02));
}

struct Scene {
  geometry::SurfaceQueries object;
  geometry::SurfaceQueries table;
  grasp::GraspTarget target;
  grasp::WrenchSpaceOptions wrench;
  grasp::Obstacles obstacles;
  Scene()
      : object(io::read_mesh(testing::data_path("ycb_021_bleach_cleanser.obj")).mesh),
        table(table_under(object.mesh())),
        target(grasp::GraspTarget::of(object)),
        wrench(grasp::default_wrench_options(object.mesh(), target.center_of_mass)) {
    obstacles.meshes.push_back(&table);
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

// The argument is the thread count (1: one core, as the throughput target is stated; 0: one per core); rates
// are per second of wall time.
void BM_PlanCandidates(benchmark::State& state, const std::string& hand_name) {
  const std::string file = hand_name.substr(0, hand_name.find('#'));
  if (file.find('/') != std::string::npos && !std::filesystem::exists(file)) {
    state.SkipWithError(("no " + file + " (set GRASPKIT_PANDA_URDF)").c_str());
    return;
  }
  const grasp::HandModel hand = grasp::load_hand(hand_name);
  grasp::PlannerOptions options;
  options.count = 5;
  options.patience = 0;  // every candidate
  options.wrench = scene().wrench;
  options.threads = int(state.range(0));
  std::size_t candidates = 0;
  for (auto _ : state) {
    const grasp::PlanResult r = grasp::plan_grasps(hand, scene().target, scene().obstacles, options);
    candidates += r.statistics.candidates;
    benchmark::DoNotOptimize(r.grasps.data());
  }
  state.counters["candidates_per_s"] = benchmark::Counter(double(candidates), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_PlanCandidates, gripper3, "gripper3")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PlanCandidates, barrett, "barrett")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PlanCandidates, human, "human")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();

// Parallel jaws from URDF (pads, soft contacts, the jaws centring themselves): the Franka hand out of the
// whole Panda ($GRASPKIT_PANDA_URDF, else the workplace's data beside the source tree), and the tests'
// fixture gripper.
std::string franka_hand() {
  const char* given = std::getenv("GRASPKIT_PANDA_URDF");
  return given ? given : std::string(GRASPKIT_SHARED_DATA_DIR) + "/urdf/franka_panda/panda.urdf#panda_hand";
}
BENCHMARK_CAPTURE(BM_PlanCandidates, franka_urdf, franka_hand())
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PlanCandidates, jaw_fixture_urdf, testing::data_path("urdf/jaw_gripper.urdf"))
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();

// The paper's objects (Table I) planned with the Barrett hand and the planner's defaults, as `graspkit plan`
// does: the 80-facet bottle (paper: 42.86 s on a 500 MHz SunBlade; target 10 ms) and a glass of 2688 facets
// (paper's 2750: 301.2 s; target 50 ms). The argument is the thread count (0: one per core); the plan is the
// same for any.
void BM_PaperObject(benchmark::State& state, bool glass) {
  const geometry::SurfaceQueries object(glass ? testing::glass(48, 14) : testing::paper_bottle());
  const grasp::GraspTarget target = grasp::GraspTarget::of(object);
  const grasp::HandModel hand = grasp::load_hand("barrett");
  grasp::PlannerOptions options;
  options.wrench = grasp::default_wrench_options(object.mesh(), target.center_of_mass);
  options.threads = int(state.range(0));
  std::size_t candidates = 0;
  for (auto _ : state) {
    const grasp::PlanResult r = grasp::plan_grasps(hand, target, {}, options);
    candidates += r.statistics.candidates;
    benchmark::DoNotOptimize(r.grasps.data());
  }
  state.counters["candidates"] = double(candidates) / double(state.iterations());
}
BENCHMARK_CAPTURE(BM_PaperObject, bottle80, false)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PaperObject, glass2688, true)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The open Barrett hand coming down onto the bleach bottle until a link touches.
void BM_ApproachUntilContact(benchmark::State& state) {
  const grasp::HandModel hand = grasp::load_hand("barrett");
  const auto& t = scene().target;
  const Vec3 a = t.frame.axes.col(1);
  grasp::Pose start = grasp::Pose::Identity();
  start.linear() << t.frame.axes.col(0), a.cross(t.frame.axes.col(0)), a;
  start.translation() = t.center_of_mass - 1.0 * a;
  start = start * hand.approach.inverse();
  grasp::CollisionWorld world;
  world.object = &scene().object;
  world.obstacles = scene().obstacles;
  const std::vector<double> open = hand.open_configuration(hand.postures.front());
  for (auto _ : state)
    benchmark::DoNotOptimize(grasp::approach_until_contact(hand, open, start, a, 2.0, world));
}
BENCHMARK(BM_ApproachUntilContact)->Unit(benchmark::kMicrosecond);

// One Barrett finger closing onto the bottle from a palm 2 cm off its side.
void BM_CloseFinger(benchmark::State& state) {
  const grasp::HandModel hand = grasp::load_hand("barrett");
  const auto& t = scene().target;
  const Vec3 a = t.frame.axes.col(1);
  const auto hit = scene().object.first_hit(t.center_of_mass - a, a, 2.0);
  grasp::Pose approach = grasp::Pose::Identity();
  approach.linear() << t.frame.axes.col(0), a.cross(t.frame.axes.col(0)), a;
  approach.translation() = hit->point - 0.02 * a;
  const grasp::Pose palm = approach * hand.approach.inverse();
  grasp::CollisionWorld world;
  world.object = &scene().object;
  const std::vector<double> open = hand.open_configuration(hand.postures.front());
  int touched = 0;
  for (auto _ : state) {
    std::vector<double> values = open;
    touched += grasp::close_finger(hand, hand.postures.front(), 2, palm, values, world).outcome ==
               grasp::FingerOutcome::touched;
  }
  state.counters["touched"] = double(touched) / double(state.iterations());
}
BENCHMARK(BM_CloseFinger)->Unit(benchmark::kMicrosecond);

void BM_BaselineClosestPoint(benchmark::State& state) {
  const Vec3 p = scene().target.center_of_mass + Vec3(0.05, 0.02, 0.01);
  for (auto _ : state) benchmark::DoNotOptimize(scene().object.closest(p).distance);
}
BENCHMARK(BM_BaselineClosestPoint)->Unit(benchmark::kMicrosecond);

void BM_BaselineHull3(benchmark::State& state) {
  const auto& t = scene().target;
  std::vector<grasp::Contact> contacts;
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(-0.5, 0.87, 0), Vec3(-0.5, -0.87, 0)}) {
    const auto hit = scene().object.first_hit(t.center_of_mass, t.frame.axes * d, 2.0);
    contacts.push_back({hit->point, hit->normal});
  }
  grasp::WrenchSpaceEvaluator evaluator;
  for (auto _ : state) benchmark::DoNotOptimize(evaluator.evaluate(contacts, scene().wrench).epsilon);
}
BENCHMARK(BM_BaselineHull3)->Unit(benchmark::kMicrosecond);

}  // namespace
