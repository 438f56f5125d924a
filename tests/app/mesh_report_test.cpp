// The figures of `inspect` from the application layer: a cube's exact volume and centre, no mass properties
// for an open mesh, and the repair a solid gets before planning reported.
#include <graspkit/app/mesh_report.h>
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/io/mesh_writer.h>

#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

namespace graspkit::testing {
namespace {

TEST(MeshReport, ACubeAndAnOpenTriangle) {
  const app::json cube = app::mesh_report(translated(box(1, 2, 3), Vec3(1, 0, 0)));
  EXPECT_EQ(cube["closed"], true);
  EXPECT_DOUBLE_EQ(cube["volume"].get<double>(), 6.0);
  EXPECT_EQ(cube["center_of_mass"], app::json({1.5, 1.0, 1.5}));
  EXPECT_NE(app::format_mesh_report(cube).find("volume"), std::string::npos);
  TriangleMesh open;
  open.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  open.triangles = {{0, 1, 2}};
  const app::json r = app::mesh_report(open);
  EXPECT_EQ(r["closed"], false);
  EXPECT_TRUE(r["volume"].is_null());
}

TEST(MeshReport, CleanedSolidTurnsAnInvertedCubeOutAndSaysSo) {
  app::json report;
  const TriangleMesh solid = app::cleaned_solid(inverted(unit_cube()), report);
  EXPECT_DOUBLE_EQ(geometry::mass_properties(solid).volume, 1.0);
  ASSERT_TRUE(report.is_object());
  EXPECT_EQ(report["reoriented"], true);
  app::json nothing;
  app::cleaned_solid(unit_cube(), nothing);
  EXPECT_TRUE(nothing.is_null()) << nothing.dump();
  // A mesh file in millimetres is read into metres.
  const std::string path = temp_dir("mesh-report") + "/cube.off";
  io::write_mesh(path, box(10, 10, 10));
  EXPECT_NEAR(geometry::mass_properties(app::MeshInput{path, "mm"}.load().mesh).volume, 1e-6, 1e-18);
}

}  // namespace
}  // namespace graspkit::testing
