// Mass properties of a 1M-triangle mesh, graspkit beside a plain array loop of the same formulas.
// Target: graspkit within 1.5x of the loop. The per_triangle counter is the time per triangle.
#include <graspkit/geometry/mass_properties.h>

#include "support/mesh_generators.h"

#include <benchmark/benchmark.h>

#include <vector>

namespace {

using graspkit::geometry::TriangleMesh;

const TriangleMesh& million_triangles() {
  static const TriangleMesh mesh = graspkit::testing::uv_sphere(0.05, 708, 708);  // 1,000,464 triangles
  return mesh;
}

void per_triangle(benchmark::State& state) {
  // Seconds per triangle, printed with an SI prefix ("2.1n" is 2.1 ns).
  state.counters["per_triangle"] =
      benchmark::Counter(double(million_triangles().triangles.size()),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_MassProperties_graspkit(benchmark::State& state) {
  const TriangleMesh& mesh = million_triangles();
  for (auto _ : state) benchmark::DoNotOptimize(graspkit::geometry::mass_properties(mesh));
  per_triangle(state);
}
BENCHMARK(BM_MassProperties_graspkit)->Unit(benchmark::kMillisecond);

// The baseline: Eberly's formulas over raw arrays about the origin, one pass, no blocking.
void BM_MassProperties_plain_loop(benchmark::State& state) {
  const TriangleMesh& mesh = million_triangles();
  const double* v = mesh.vertices[0].data();
  const std::int32_t* t = mesh.triangles[0].data();
  const std::size_t n = mesh.triangles.size();
  for (auto _ : state) {
    double s[10] = {};
    for (std::size_t f = 0; f < n; ++f) {
      const double* a = v + 3 * t[3 * f];
      const double* b = v + 3 * t[3 * f + 1];
      const double* c = v + 3 * t[3 * f + 2];
      const double d = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                       a[2] * (b[0] * c[1] - b[1] * c[0]);
      const double mx = a[0] + b[0] + c[0], my = a[1] + b[1] + c[1], mz = a[2] + b[2] + c[2];
      s[0] += d;
      s[1] += d * mx;
      s[2] += d * my;
      s[3] += d * mz;
      s[4] += d * (a[0] * a[0] + b[0] * b[0] + c[0] * c[0] + mx * mx);
      s[5] += d * (a[1] * a[1] + b[1] * b[1] + c[1] * c[1] + my * my);
      s[6] += d * (a[2] * a[2] + b[2] * b[2] + c[2] * c[2] + mz * mz);
      s[7] += d * (a[0] * a[1] + b[0] * b[1] + c[0] * c[1] + mx * my);
      s[8] += d * (a[1] * a[2] + b[1] * b[2] + c[1] * c[2] + my * mz);
      s[9] += d * (a[2] * a[0] + b[2] * b[0] + c[2] * c[0] + mz * mx);
    }
    benchmark::DoNotOptimize(s);
  }
  per_triangle(state);
}
BENCHMARK(BM_MassProperties_plain_loop)->Unit(benchmark::kMillisecond);

}  // namespace
