// Cutting a glass (a solid of revolution with a cavity) across its wall, both sides with caps: graspkit's
// split beside CGAL's PMP::clip with clip_volume run on both sides of the same plane, at 2.7k, 100k and 1M
// triangles. Targets: <= 0.1 ms at 2.7k, <= 40 ms at 1M, >= 20x faster than the CGAL clip.
#include <graspkit/geometry/plane_split.h>

#include "support/mesh_generators.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/clip.h>
#include <CGAL/Surface_mesh.h>
#include <benchmark/benchmark.h>

#include <map>

namespace {

using graspkit::geometry::TriangleMesh;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;

// Segments and rings of the three sizes, as the acceptance checks' mkglass makes them.
const TriangleMesh& glass(int size) {
  static std::map<int, TriangleMesh> cache;
  static const std::map<int, std::pair<int, int>> shape = {{0, {32, 20}}, {1, {256, 100}}, {2, {1024, 250}}};
  auto it = cache.find(size);
  if (it == cache.end())
    it = cache.emplace(size, graspkit::testing::glass(shape.at(size).first, shape.at(size).second)).first;
  return it->second;
}

void label(benchmark::State& state) {
  state.counters["triangles"] = double(glass(int(state.range(0))).triangles.size());
}

const graspkit::geometry::Plane kAcross{{0, 0, 0.06}, {0, 0, 1}};

void BM_Split_graspkit(benchmark::State& state) {
  const TriangleMesh& mesh = glass(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(graspkit::geometry::split(mesh, kAcross));
  label(state);
}
BENCHMARK(BM_Split_graspkit)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_Split_CGAL_clip_both_sides(benchmark::State& state) {
  const TriangleMesh& mesh = glass(int(state.range(0)));
  SurfaceMesh sm;
  for (const auto& v : mesh.vertices) sm.add_vertex(K::Point_3(v.x(), v.y(), v.z()));
  for (const auto& t : mesh.triangles)
    sm.add_face(SurfaceMesh::Vertex_index(t[0]), SurfaceMesh::Vertex_index(t[1]),
                SurfaceMesh::Vertex_index(t[2]));
  const K::Plane_3 plane(K::Point_3(0, 0, 0.06), K::Vector_3(0, 0, 1));
  for (auto _ : state) {
    state.PauseTiming();
    SurfaceMesh below = sm, above = sm;
    state.ResumeTiming();
    CGAL::Polygon_mesh_processing::clip(below, plane, CGAL::parameters::clip_volume(true));
    CGAL::Polygon_mesh_processing::clip(above, plane.opposite(), CGAL::parameters::clip_volume(true));
    benchmark::DoNotOptimize(below.number_of_faces() + above.number_of_faces());
  }
  label(state);
}
BENCHMARK(BM_Split_CGAL_clip_both_sides)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace
