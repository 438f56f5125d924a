// The exact plane split: closed parts whose volumes add up, planes through vertices, edges and faces, nested
// cap loops, and bad input.
#include <graspkit/common/error.h>
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/geometry/mesh_repair.h>
#include <graspkit/geometry/plane_split.h>
#include <graspkit/io/mesh_reader.h>

#include "support/invariants.h"
#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace graspkit::testing {
namespace {

using geometry::Plane;
using geometry::split;

double volume(const TriangleMesh& m) { return geometry::mass_properties(m).volume; }

// Both sides closed solids whose volumes add up to the input's. With `allow_pinches`, a side may keep a
// vertex where two of its wedges meet (a saddle vertex exactly on the plane).
void expect_valid_split(const TriangleMesh& mesh, const Plane& plane, bool allow_pinches = false) {
  const auto r = split(mesh, plane);
  const double total = volume(mesh);
  double sum = 0;
  for (const auto* s : {&r.below, &r.above}) {
    if (s->mesh.empty()) continue;
    if (allow_pinches) {
      geometry::ValidityOptions fast;
      fast.check_self_intersections = false;
      const auto v = geometry::check_validity(s->mesh, fast);
      EXPECT_TRUE(v.closed && v.edge_manifold && v.oriented && v.degenerate_faces == 0);
    } else {
      EXPECT_TRUE(is_closed_solid(s->mesh)) << (s == &r.below ? "below" : "above");
    }
    EXPECT_EQ(s->source_triangle.size(), s->mesh.triangles.size());
    sum += volume(s->mesh);
  }
  EXPECT_NEAR(sum, total, 1e-12 * total);
}

TEST(Split, CubeInHalvesExactly) {
  const auto r = split(unit_cube(), {{0.5, 0.5, 0.5}, {1, 0, 0}});
  EXPECT_TRUE(is_closed_solid(r.below.mesh));
  EXPECT_TRUE(is_closed_solid(r.above.mesh));
  EXPECT_EQ(volume(r.below.mesh), 0.5);
  EXPECT_EQ(volume(r.above.mesh), 0.5);
  EXPECT_GT(r.below.cap_triangles, 0u);
  EXPECT_EQ(r.below.cap_triangles, r.above.cap_triangles);
  EXPECT_LT(geometry::bounding_box(r.below.mesh).max.x(), 0.5 + 1e-15);
}

TEST(Split, TwoCubesThroughTheirSharedVertexLayer) {
  TriangleMesh two = merged(unit_cube(), translated(unit_cube(), Vec3(1, 0, 0)));
  // Join them into one box: drop the two internal faces x = 1 and weld.
  geometry::weld_by_position(two);
  geometry::RepairReport report;
  two = geometry::repair_mesh(two, {}, report);  // removes the internal pair of faces as a zero-volume fin
  ASSERT_TRUE(is_closed_solid(two));
  ASSERT_DOUBLE_EQ(volume(two), 2.0);
  const auto r = split(two, {{1, 0, 0}, {1, 0, 0}});
  EXPECT_EQ(r.cut_vertices, 0u);  // every crossing is an existing vertex
  EXPECT_EQ(volume(r.below.mesh), 1.0);
  EXPECT_EQ(volume(r.above.mesh), 1.0);
  EXPECT_TRUE(is_closed_solid(r.below.mesh));
  EXPECT_TRUE(is_closed_solid(r.above.mesh));
}

TEST(Split, PlaneThroughAFaceLeavesOneSideEmpty) {
  for (double z : {0.0, 1.0}) {
    const auto r = split(unit_cube(), {{0, 0, z}, {0, 0, 1}});
    const auto& kept = z == 0 ? r.above : r.below;
    const auto& gone = z == 0 ? r.below : r.above;
    EXPECT_TRUE(gone.mesh.empty());
    EXPECT_TRUE(gone.mesh.vertices.empty());
    EXPECT_EQ(kept.mesh.triangles.size(), 12u);
    EXPECT_EQ(kept.cap_triangles, 0u);
    EXPECT_EQ(volume(kept.mesh), 1.0);
  }
}

TEST(Split, PlaneThroughDiagonalEdges) {
  expect_valid_split(unit_cube(), {{0, 0, 0}, {1, -1, 0}});
  expect_valid_split(unit_cube(), {{0, 0, 0}, {1, 1, 1}});  // through a corner
  expect_valid_split(unit_cube(), {{1, 0, 0}, {1, 1, 1}});  // through three corners
}

TEST(Split, PlaneThatMissesGivesTheWholeMeshOnOneSide) {
  const TriangleMesh s = uv_sphere(1, 8, 16);
  const auto r = split(s, {{0, 0, 5}, {0, 0, 1}});
  EXPECT_TRUE(r.above.mesh.empty());
  EXPECT_EQ(r.below.mesh.triangles, s.triangles);
  EXPECT_EQ(r.below.mesh.vertices, s.vertices);
}

TEST(Split, GlassAcrossItsWallHasAnAnnularCap) {
  // The paper's Fig. 7: the base is a cup (Euler characteristic 2), the top a ring (0).
  const TriangleMesh g = glass(32, 20);
  const auto r = split(g, {{0, 0, 0.06}, {0, 0, 1}});
  geometry::ValidityOptions fast;
  fast.check_self_intersections = false;
  EXPECT_EQ(geometry::check_validity(r.below.mesh, fast).euler_characteristic, 2);
  EXPECT_EQ(geometry::check_validity(r.above.mesh, fast).euler_characteristic, 0);
  EXPECT_EQ(geometry::check_validity(r.above.mesh, fast).genus, 1);
  expect_valid_split(g, {{0, 0, 0.06}, {0, 0, 1}});
  // An annulus between two 32-gons needs at least 64 triangles; a disc would need 30 per loop.
  EXPECT_GE(r.above.cap_triangles, 64u);
}

TEST(Split, TorusAcrossItsHoleAndThroughItsAxis) {
  const TriangleMesh t = torus(0.1, 0.03, 48, 24);
  const auto equator = split(t, {{0, 0, 0}, {0, 0, 1}});  // annular caps, each side a ring
  geometry::ValidityOptions fast;
  fast.check_self_intersections = false;
  EXPECT_EQ(geometry::check_validity(equator.above.mesh, fast).genus, 1);
  const auto axial = split(t, {{0, 0, 0}, {1, 0.3, 0}});  // two discs per side, each side one C-shaped piece
  EXPECT_EQ(geometry::check_validity(axial.above.mesh, fast).components, 1u);
  EXPECT_EQ(geometry::check_validity(axial.above.mesh, fast).genus, 0);
  expect_valid_split(t, {{0, 0, 0}, {0, 0, 1}});
  expect_valid_split(t, {{0, 0, 0}, {1, 0.3, 0}});
  // A plane across the tube on one side of the ring cuts off a single piece, and leaves a C.
  const auto chord = split(t, {{0, 0.05, 0}, {0, 1, 0}});  // beyond the inner rim
  EXPECT_EQ(geometry::check_validity(chord.above.mesh, fast).components, 1u);
  EXPECT_EQ(geometry::check_validity(chord.above.mesh, fast).genus, 0);
  EXPECT_EQ(geometry::check_validity(chord.below.mesh, fast).genus, 0);
}

TEST(Split, ASideCanHoldSeveralPieces) {
  const TriangleMesh two = merged(uv_sphere(1, 12, 24), translated(uv_sphere(1, 12, 24), Vec3(3, 0, 0)));
  const auto r = split(two, {{0, 0, 0.1}, {0, 0, 1}});
  geometry::ValidityOptions fast;
  fast.check_self_intersections = false;
  EXPECT_EQ(geometry::check_validity(r.below.mesh, fast).components, 2u);
  EXPECT_EQ(geometry::check_validity(r.above.mesh, fast).components, 2u);
  expect_valid_split(two, {{0, 0, 0.1}, {0, 0, 1}});
}

TEST(Split, RandomPlanesThroughSolidsAndVertices) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> gauss;
  const TriangleMesh bowl = io::read_mesh(data_path("tri_evo_bowl.obj")).mesh;
  geometry::RepairReport report;
  const TriangleMesh mug =
      geometry::repair_mesh(io::read_mesh(data_path("ycb_025_mug.obj")).mesh, {}, report);
  for (const TriangleMesh* m : {&bowl, &mug}) {
    const Vec3 com = geometry::mass_properties(*m).center_of_mass;
    for (int i = 0; i < 6; ++i) {
      const Vec3 normal(gauss(rng), gauss(rng), gauss(rng));
      expect_valid_split(*m, {com, normal});
      // Through a vertex of the mesh, and axis-aligned through a vertex (many vertices on the plane).
      const Vec3& v = m->vertices[std::size_t(rng() % m->vertices.size())];
      expect_valid_split(*m, {v, normal});
      expect_valid_split(*m, {v, Vec3::Unit(int(rng() % 3))}, true);
    }
  }
}

TEST(Split, PlaneWithinRoundingOfAWholeMeridian) {
  // Regression: the paper's bottle cut by its inertial plane y ≈ 0, which passes within 1e-18 of every vertex
  // of two meridians and of both poles. Crossings that close to a vertex used to coincide in the cap's
  // projection.
  const TriangleMesh bottle = paper_bottle();
  const auto mass = geometry::mass_properties(bottle);
  const auto axes = geometry::principal_frame(mass.inertia).axes;
  for (int k = 0; k < 3; ++k) expect_valid_split(bottle, {mass.center_of_mass, axes.col(k)}, true);
  expect_valid_split(
      bottle,
      {{0, -1.1395981663397984e-18, 0.10345403452428749}, {0, 1.0000000000000002, 1.8214596497756474e-17}},
      true);
}

TEST(Split, FarFromTheOriginVolumesStillAddUp) {
  const TriangleMesh far = translated(uv_sphere(0.05, 24, 48), Vec3(1000, 1000, -1000));
  expect_valid_split(far, {{1000.01, 1000, -1000}, {1, 0.2, 0.1}});
}

TEST(Split, SourceTrianglesPointIntoTheInput) {
  const TriangleMesh s = uv_sphere(1, 12, 24);
  const auto r = split(s, {{0, 0, 0.1}, {0.1, 0, 1}});
  for (const auto* side : {&r.below, &r.above}) {
    std::size_t caps = 0;
    for (std::size_t i = 0; i < side->mesh.triangles.size(); ++i) {
      const std::int32_t f = side->source_triangle[i];
      if (f < 0) {
        ++caps;
        continue;
      }
      ASSERT_LT(std::size_t(f), s.triangles.size());
      // Each piece lies in the plane of its source triangle.
      const auto& t = s.triangles[f];
      const Vec3 n =
          (s.vertices[t[1]] - s.vertices[t[0]]).cross(s.vertices[t[2]] - s.vertices[t[0]]).normalized();
      for (std::int32_t v : side->mesh.triangles[i])
        EXPECT_NEAR(n.dot(side->mesh.vertices[v] - s.vertices[t[0]]), 0.0, 1e-12);
    }
    EXPECT_EQ(caps, side->cap_triangles);
  }
}

// Every directed edge meets its opposite as often as it occurs (SPEC §13: a part of overlapping solids has
// its cap triangles twice where they overlap, so closedness is counted with multiplicity).
::testing::AssertionResult edges_balanced(const TriangleMesh& m) {
  std::map<std::pair<std::int32_t, std::int32_t>, int> net;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::int32_t a = t[k], b = t[(k + 1) % 3];
      net[{std::min(a, b), std::max(a, b)}] += a < b ? 1 : -1;
    }
  for (const auto& [edge, n] : net)
    if (n != 0)
      return ::testing::AssertionFailure() << "edge " << edge.first << "-" << edge.second << " off by " << n;
  if (m.triangles.empty()) return ::testing::AssertionFailure() << "empty";
  return ::testing::AssertionSuccess();
}

// A split of solids that overlap, never united: both parts closed, and each part's (winding-number) volume
// the sum of what the solids on their own leave on that side.
void expect_overlapping_split(const TriangleMesh& a, const TriangleMesh& b, const Plane& plane) {
  const auto r = split(merged(a, b), plane);
  const auto ra = split(a, plane), rb = split(b, plane);
  EXPECT_TRUE(edges_balanced(r.below.mesh));
  EXPECT_TRUE(edges_balanced(r.above.mesh));
  const double scale = volume(a) + volume(b);
  EXPECT_NEAR(volume(r.below.mesh), volume(ra.below.mesh) + volume(rb.below.mesh), 1e-14 * scale);
  EXPECT_NEAR(volume(r.above.mesh), volume(ra.above.mesh) + volume(rb.above.mesh), 1e-14 * scale);
  EXPECT_NEAR(volume(r.below.mesh) + volume(r.above.mesh), scale, 1e-14 * scale);
}

// Every edge in exactly two triangles, once each way: closed and edge-manifold, each cap once.
::testing::AssertionResult edge_manifold(const TriangleMesh& m) {
  std::map<std::pair<std::int32_t, std::int32_t>, int> uses;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++uses[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, n] : uses)
    if (n != 1 || uses.count({edge.second, edge.first}) == 0 || uses.at({edge.second, edge.first}) != 1)
      return ::testing::AssertionFailure() << "edge " << edge.first << "-" << edge.second << " used " << n;
  return ::testing::AssertionSuccess();
}

TEST(Split, SeparateShellsThatOverlapAreCappedEachOnItsOwn) {
  // A cylinder pushed through a cube's wall (a mug's handle), two shells of one mesh: each side is each
  // shell's piece, each with its own cap, so the sides are edge-manifold, not caps doubled where the
  // sections overlap; the volumes are the shells' own.
  const TriangleMesh cube = unit_cube(), handle = translated(cylinder(0.2, 1, 24), {1.0, 0.5, 0.2});
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 8; ++i) {
    const Plane plane{{0.95, 0.5, 0.6}, {gauss(rng), gauss(rng), gauss(rng)}};
    const auto r = split(merged(cube, handle), plane);
    EXPECT_TRUE(edge_manifold(r.below.mesh));
    EXPECT_TRUE(edge_manifold(r.above.mesh));
    expect_overlapping_split(cube, handle, plane);
  }
}

TEST(Split, NestedShellsAreCappedTwiceWhereTheyOverlap) {
  // A bar inside a cube, both outward: the section x = 0.75 is the cube's square with the bar's inside it,
  // covered twice there (each shell's cap once, so the sides stay edge-manifold although the loops never
  // meet).
  const TriangleMesh cube = unit_cube(), bar = translated(box(1, 0.5, 0.5), {0.5, 0.25, 0.25});
  const auto r = split(merged(cube, bar), {{0.75, 0, 0}, {1, 0, 0}});
  EXPECT_TRUE(edges_balanced(r.below.mesh));
  EXPECT_TRUE(edge_manifold(r.below.mesh));
  EXPECT_TRUE(edge_manifold(r.above.mesh));
  EXPECT_EQ(volume(r.below.mesh), 0.75 + 0.25 * 0.25);
  EXPECT_EQ(volume(r.above.mesh), 0.25 + 0.75 * 0.25);
  expect_overlapping_split(cube, bar, {{0.7, 0.5, 0.5}, {1, 0.3, 0.2}});
}

TEST(Split, CrossingSectionsOfOverlappingSolids) {
  // The bar now leaves the cube through its side y = 1: the two sections cross at two points, which the cap
  // constructs (exactly, here: y = 1, z = 0.25 and 0.75).
  const TriangleMesh cube = unit_cube(), bar = translated(box(1, 1, 0.5), {0.5, 0.25, 0.25});
  const auto r = split(merged(cube, bar), {{0.75, 0, 0}, {1, 0, 0}});
  EXPECT_TRUE(edges_balanced(r.below.mesh));
  EXPECT_TRUE(edges_balanced(r.above.mesh));
  EXPECT_EQ(volume(r.below.mesh), 0.75 + 0.25 * 0.5);
  EXPECT_EQ(volume(r.above.mesh), 0.25 + 0.75 * 0.5);
  // Oblique planes, and a cylinder pushed through the cube's wall (a mug's handle).
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss;
  const TriangleMesh handle = translated(cylinder(0.2, 1, 24), {1.0, 0.5, 0.2});
  for (int i = 0; i < 8; ++i) {
    const Vec3 normal(gauss(rng), gauss(rng), gauss(rng));
    expect_overlapping_split(cube, bar, {{0.8, 0.9, 0.5}, normal});
    expect_overlapping_split(cube, handle, {{0.95, 0.5, 0.6}, normal});
  }
}

TEST(Split, CoincidentShellsAndCutsOfParts) {
  // The same cube twice: two shells, each cut and capped on its own, the caps at the same place.
  const auto twice = split(merged(unit_cube(), unit_cube()), {{0.5, 0.5, 0.5}, {1, 0.2, 0.1}});
  EXPECT_TRUE(edges_balanced(twice.below.mesh));
  EXPECT_NEAR(volume(twice.below.mesh), 1.0, 1e-15);
  // A part with a doubled cap is cut again (the decomposition's next level).
  const TriangleMesh cube = unit_cube(), bar = translated(box(1, 0.5, 0.5), {0.5, 0.25, 0.25});
  const TriangleMesh part = split(merged(cube, bar), {{0.75, 0, 0}, {1, 0, 0}}).below.mesh;
  const auto again = split(part, {{0.5, 0.5, 0.5}, {0, 1, 0.1}});
  EXPECT_TRUE(edges_balanced(again.below.mesh));
  EXPECT_TRUE(edges_balanced(again.above.mesh));
  EXPECT_NEAR(volume(again.below.mesh) + volume(again.above.mesh), volume(part), 1e-15);
}

TEST(Split, DegenerateSolidWhoseSectionHasNoArea) {
  // Found by fuzz_split: a unit cube with its corner (0,0,0) moved onto (1,1,0), cut by a tilted plane whose
  // section is a line; the cap's triangulation is one-dimensional (it crashed walking faces it does not
  // have).
  TriangleMesh cube = unit_cube();
  for (Vec3& v : cube.vertices)
    if (v.isZero()) v = Vec3(1, 1, 0);
  try {
    const auto r = split(cube, {{1.125, 0.0625, 0}, {7.0 / 16, -79.0 / 16, -79.0 / 16}});
    EXPECT_TRUE(edges_balanced(r.below.mesh));
    EXPECT_TRUE(edges_balanced(r.above.mesh));
    EXPECT_NEAR(volume(r.below.mesh) + volume(r.above.mesh), volume(cube), 1e-14);
  } catch (const Error&) {  // or refused: never a crash
  }
}

TEST(Split, OverlappingScanOfAMug) {
  // The YCB mug: its handle passes through its wall (229 self-intersecting pairs), so the cut through both
  // has crossing loops.
  geometry::RepairReport report;
  const TriangleMesh mug =
      geometry::repair_mesh(io::read_mesh(data_path("ycb_025_mug.obj")).mesh, {}, report);
  const auto mass = geometry::mass_properties(mug);
  const auto axes = geometry::principal_frame(mass.inertia).axes;
  for (int k = 0; k < 3; ++k) {
    const auto r = split(mug, {mass.center_of_mass, axes.col(k)});
    EXPECT_TRUE(edges_balanced(r.below.mesh));
    EXPECT_TRUE(edges_balanced(r.above.mesh));
    EXPECT_NEAR(volume(r.below.mesh) + volume(r.above.mesh), mass.volume, 1e-12 * mass.volume);
  }
}

TEST(Split, IsDeterministic) {
  const TriangleMesh t = torus(0.1, 0.03, 32, 16);
  const Plane p{{0.01, 0.02, 0.0}, {0.3, 0.1, 1}};
  const auto a = split(t, p), b = split(t, p);
  EXPECT_EQ(a.above.mesh.triangles, b.above.mesh.triangles);
  EXPECT_EQ(a.above.mesh.vertices, b.above.mesh.vertices);
  EXPECT_EQ(a.below.mesh.triangles, b.below.mesh.triangles);
}

TEST(Split, OpenMeshAcrossItsHoleIsAnError) {
  TriangleMesh open = cylinder(1, 1, 16);
  open.triangles.erase(open.triangles.begin());  // a wall triangle, which the plane z = 0.5 crosses
  EXPECT_THROW(split(open, {{0, 0, 0.5}, {0, 0, 1}}), Error);
}

TEST(Split, BadPlaneIsAnError) {
  EXPECT_THROW(split(unit_cube(), {{0, 0, 0}, {0, 0, 0}}), Error);
  EXPECT_THROW(split(unit_cube(), {{0, 0, 0}, {std::nan(""), 0, 1}}), Error);
}

}  // namespace
}  // namespace graspkit::testing
