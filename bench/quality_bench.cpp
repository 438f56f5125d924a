// Force closure and ε of random grasps (contacts on a sphere and a box), graspkit beside qhull ("Qt", the
// library GraspIt, Simox, OpenRAVE and Dex-Net call) on the same wrench sets, with and without the hull's
// volume. Targets: 30x qhull for ε at 3 contacts x 8 edges (<= 50 us), 10x at 5 x 8.
#include <graspkit/grasp/wrench/wrench_space.h>

#include "support/qhull_reference.h"

#include <benchmark/benchmark.h>

#include <map>
#include <random>

namespace {

using graspkit::geometry::Vec3;
using graspkit::grasp::Contact;

struct Grasp {
  std::vector<Contact> contacts;
  graspkit::grasp::WrenchSpaceOptions options;
};

const std::vector<Grasp>& grasps(int contact_count) {
  static std::map<int, std::vector<Grasp>> cache;
  auto& set = cache[contact_count];
  if (set.empty()) {
    std::mt19937_64 rng(17 + contact_count);
    std::uniform_real_distribution<double> unit(-1, 1);
    for (int g = 0; g < 64; ++g) {
      Grasp grasp;
      for (int i = 0; i < contact_count; ++i) {
        const Vec3 d = Vec3(unit(rng), unit(rng), unit(rng)).normalized();
        grasp.contacts.push_back({0.05 * d, d});
      }
      grasp.options.torque_scale = 0.05;
      set.push_back(grasp);
    }
  }
  return set;
}

void evaluate_each(benchmark::State& state, bool volume) {
  const auto& set = grasps(int(state.range(0)));
  graspkit::grasp::WrenchSpaceEvaluator evaluator;
  std::size_t i = 0;
  for (auto _ : state) {
    const Grasp& g = set[i++ % set.size()];
    benchmark::DoNotOptimize(evaluator.evaluate(g.contacts, g.options, volume));
  }
}

void BM_Quality_graspkit(benchmark::State& state) { evaluate_each(state, true); }
BENCHMARK(BM_Quality_graspkit)->Arg(3)->Arg(5)->Unit(benchmark::kMicrosecond);

// ε and force closure without the volume: only the part of the hull that decides the origin (what the
// planner asks of every candidate).
void BM_Epsilon_graspkit(benchmark::State& state) { evaluate_each(state, false); }
BENCHMARK(BM_Epsilon_graspkit)->Arg(3)->Arg(5)->Unit(benchmark::kMicrosecond);

void BM_Quality_qhull(benchmark::State& state) {
  const auto& set = grasps(int(state.range(0)));
  std::vector<std::vector<graspkit::geometry::Point6>> wrenches;
  for (const Grasp& g : set) wrenches.push_back(graspkit::grasp::contact_wrenches(g.contacts, g.options));
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(graspkit::testing::qhull_epsilon(wrenches[i++ % wrenches.size()]));
}
BENCHMARK(BM_Quality_qhull)->Arg(3)->Arg(5)->Unit(benchmark::kMicrosecond);

}  // namespace
