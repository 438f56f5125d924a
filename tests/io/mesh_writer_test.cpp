// Writers: what each format writes reads back bit for bit; what cannot be written is an error.
#include <graspkit/common/error.h>
#include <graspkit/io/mesh_reader.h>
#include <graspkit/io/mesh_writer.h>

#include "support/invariants.h"
#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <random>

namespace graspkit::testing {
namespace {

using io::read_mesh;

// A mesh whose coordinates need all 17 digits, and some that are awkward to print.
TriangleMesh awkward_mesh() {
  TriangleMesh m = uv_sphere(1.0 / 3.0, 6, 9);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-1e-3, 1e-3);
  for (Vec3& v : m.vertices) v += Vec3(jitter(rng), jitter(rng), jitter(rng));
  m.vertices[2] = {5e-324, -0.0, 1e300};
  m.vertices[3] = {0.1, 0.2, 0.30000000000000004};
  return m;
}

class RoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(RoundTrip, WriteThenReadGivesTheSameMeshBitForBit) {
  const TriangleMesh m = awkward_mesh();
  const std::string format = GetParam();
  const std::string path = temp_dir("roundtrip") + "/mesh." + format;
  io::write_mesh(path, m);
  const TriangleMesh back = read_mesh(path).mesh;
  expect_same_corners(back, m);
  if (format != "stl") {  // STL has no shared vertices: welding numbers them in order of first use
    EXPECT_EQ(back.triangles, m.triangles);
    EXPECT_EQ(back.vertices.size(), m.vertices.size());
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip, ::testing::Values("off", "obj", "ply", "stl"));

TEST(Writer, UnknownExtensionIsAnError) {
  EXPECT_THROW(io::write_mesh(temp_dir("writer") + "/mesh.xyz", unit_cube()), Error);
  EXPECT_THROW(io::write_mesh("/nonexistent/dir/mesh.obj", unit_cube()), Error);
}

}  // namespace
}  // namespace graspkit::testing
