// `repair` from the application layer: what changed, counted as `repair --json` counts it, the union of
// overlapping parts on request, and a clear error when the union is asked of a mesh the repair left open.
#include <graspkit/app/repair.h>
#include <graspkit/common/error.h>
#include <graspkit/geometry/mass_properties.h>

#include "support/invariants.h"
#include "support/mesh_generators.h"

#include <gtest/gtest.h>

namespace graspkit::testing {
namespace {

TEST(Repair, ChangesAndTheUnionOnRequest) {
  TriangleMesh holed = inverted(unit_cube());
  holed.triangles.pop_back();  // a hole of three edges, filled
  app::RepairJob job;
  job.welded_at_load = 5;
  const app::RepairOutcome out = app::repair(holed, job);
  EXPECT_TRUE(is_closed_solid(out.mesh));
  EXPECT_NEAR(geometry::mass_properties(out.mesh).volume, 1.0, 1e-15);
  EXPECT_EQ(out.changed["holes_filled"], 1);
  EXPECT_EQ(out.changed["reoriented"], true);
  EXPECT_EQ(out.changed["welded_vertices"], 5);
  EXPECT_FALSE(out.changed.contains("self_intersecting_pairs_resolved"));

  job.resolve_self_intersections = true;
  const TriangleMesh boxes = merged(unit_cube(), translated(box(1, 0.5, 1), {0.5, 0.25, 0.25}));
  const app::RepairOutcome united = app::repair(boxes, job);
  EXPECT_NEAR(geometry::mass_properties(united.mesh).volume, 1.3125, 1e-14);
  EXPECT_GT(united.changed["self_intersecting_pairs_resolved"].get<std::size_t>(), 0u);

  job.repair.max_hole_edges = 0;  // the hole stays: no union of an open mesh
  job.name = "holed.obj";
  try {
    app::repair(holed, job);
    FAIL() << "the union of an open mesh was attempted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("holed.obj"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspkit::testing
