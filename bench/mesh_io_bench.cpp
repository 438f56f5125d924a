// Loading a 1M-triangle binary STL and a binary PLY from disk (target <= 0.5 s each), beside the raw read of
// the same bytes: what parsing and welding add to the I/O.
#include <graspkit/io/mesh_reader.h>

#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <benchmark/benchmark.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

namespace {

using graspkit::geometry::TriangleMesh;

const TriangleMesh& million_triangles() {
  static const TriangleMesh mesh = graspkit::testing::uv_sphere(0.05, 708, 708);
  return mesh;
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

const std::string& stl_file() {
  static const std::string path = [] {
    const std::string p = graspkit::testing::temp_dir("bench-io") + "/million.stl";
    write_bytes(p, graspkit::testing::binary_stl(million_triangles()));
    return p;
  }();
  return path;
}

const std::string& ply_file() {
  static const std::string path = [] {
    const TriangleMesh& m = million_triangles();
    std::string bytes =
        "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(m.vertices.size()) +
        "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
        std::to_string(m.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& v : m.vertices) bytes.append(reinterpret_cast<const char*>(v.data()), 24);
    for (const auto& t : m.triangles) {
      bytes += '\x03';
      bytes.append(reinterpret_cast<const char*>(t.data()), 12);
    }
    const std::string p = graspkit::testing::temp_dir("bench-io-ply") + "/million.ply";
    write_bytes(p, bytes);
    return p;
  }();
  return path;
}

void BM_Load_binary_STL(benchmark::State& state) {
  const std::string& path = stl_file();
  for (auto _ : state) benchmark::DoNotOptimize(graspkit::io::read_mesh(path));
}
BENCHMARK(BM_Load_binary_STL)->Unit(benchmark::kMillisecond);

void BM_Load_binary_PLY(benchmark::State& state) {
  const std::string& path = ply_file();
  for (auto _ : state) benchmark::DoNotOptimize(graspkit::io::read_mesh(path));
}
BENCHMARK(BM_Load_binary_PLY)->Unit(benchmark::kMillisecond);

// Baseline: reading the STL's bytes into memory, nothing else.
void BM_Read_bytes_only(benchmark::State& state) {
  const std::string& path = stl_file();
  for (auto _ : state) {
    std::ifstream f(path, std::ios::binary | std::ios::ate);
    std::unique_ptr<char[]> bytes(new char[std::size_t(f.tellg())]);
    f.seekg(0);
    f.read(bytes.get(), std::streamsize(std::filesystem::file_size(path)));
    benchmark::DoNotOptimize(bytes.get());
  }
}
BENCHMARK(BM_Read_bytes_only)->Unit(benchmark::kMillisecond);

}  // namespace
