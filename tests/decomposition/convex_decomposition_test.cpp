// The convex decomposition (SPEC §15): parts convex and closed, every vertex of the solid in some part, every
// part inside the solid's hull of its own points, and the concavity reported an upper bound of what dense
// sampling finds.
#include <graspkit/common/error.h>
#include <graspkit/decomposition/convex_decomposition.h>
#include <graspkit/geometry/convex_hull_3d.h>
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/geometry/mesh_repair.h>
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/io/mesh_reader.h>

#include "support/invariants.h"
#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace graspkit::testing {
namespace {

using decomposition::convex_decomposition;
using decomposition::ConvexDecomposition;

// The largest signed distance of a point above a face plane of the hull (≤ 0 inside).
double height_above(const TriangleMesh& hull, const Vec3& p) {
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& t : hull.triangles) {
    const Vec3 &a = hull.vertices[t[0]], &b = hull.vertices[t[1]], &c = hull.vertices[t[2]];
    const Vec3 n = (b - a).cross(c - a);
    if (n.norm() > 0) worst = std::max(worst, n.normalized().dot(p - a));
  }
  return worst;
}

void expect_valid(const TriangleMesh& solid, const ConvexDecomposition& d) {
  const double diagonal = geometry::bounding_box(solid).diagonal();
  double parts_volume = 0;
  for (const auto& part : d.parts) {
    EXPECT_TRUE(is_closed_solid(part.hull));
    for (const Vec3& v : part.hull.vertices)
      EXPECT_LE(height_above(part.hull, v), 1e-9 * diagonal);  // convex
    parts_volume += geometry::mass_properties(part.hull).volume;
    EXPECT_LE(part.concavity, d.max_concavity);
  }
  for (const Vec3& v : solid.vertices) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& part : d.parts) best = std::min(best, height_above(part.hull, v));
    EXPECT_LE(best, 1e-9 * diagonal) << "a vertex of the solid outside every part";
  }
  EXPECT_GT(parts_volume, 0);
}

// The largest distance of random points of the parts' surfaces to the solid's surface.
double sampled_concavity(const TriangleMesh& solid, const ConvexDecomposition& d, int per_part) {
  const geometry::SurfaceQueries surface(solid);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0, 1);
  double worst = 0;
  for (const auto& part : d.parts)
    for (int i = 0; i < per_part; ++i) {
      const auto& t = part.hull.triangles[std::size_t(unit(random) * double(part.hull.triangles.size())) %
                                          part.hull.triangles.size()];
      double u = unit(random), v = unit(random);
      if (u + v > 1) u = 1 - u, v = 1 - v;
      const Vec3& a = part.hull.vertices[t[0]];
      const Vec3 p = a + u * (part.hull.vertices[t[1]] - a) + v * (part.hull.vertices[t[2]] - a);
      worst = std::max(worst, surface.closest(p).distance);
    }
  return worst;
}

// The L-shaped prism [0,3]x[0,1] ∪ [0,1]x[0,3], z in [0,1].
TriangleMesh l_prism() {
  const double xy[6][2] = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
  TriangleMesh m;
  for (double z : {0.0, 1.0})
    for (const auto& p : xy) m.vertices.push_back({p[0], p[1], z});
  const int fan[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}};
  for (const auto& f : fan) {
    m.triangles.push_back({f[0] + 6, f[1] + 6, f[2] + 6});  // top, counter-clockwise from above
    m.triangles.push_back({f[0], f[2], f[1]});              // bottom
  }
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    m.triangles.push_back({i, j, j + 6});
    m.triangles.push_back({i, j + 6, i + 6});
  }
  return m;
}

TEST(ConvexDecomposition, AConvexSolidIsOnePartItsOwnHull) {
  const TriangleMesh cube = box(0.1, 0.2, 0.3);
  const ConvexDecomposition d = convex_decomposition(cube);
  ASSERT_EQ(d.parts.size(), 1u);
  EXPECT_NEAR(geometry::mass_properties(d.parts[0].hull).volume, 0.006, 1e-15);
  EXPECT_LE(d.max_concavity, d.bound);
  expect_valid(cube, d);
}

TEST(ConvexDecomposition, AnLShapeIsCutAtItsReflexEdge) {
  // [0,3]x[0,1]x[0,1] united with [0,1]x[0,3]x[0,1]: its hull strays 0.7 from it; slabs along its faces do
  // not.
  const TriangleMesh l_shape = l_prism();
  ASSERT_NEAR(geometry::mass_properties(l_shape).volume, 5.0, 1e-14);
  const ConvexDecomposition d = convex_decomposition(l_shape);
  EXPECT_GE(d.parts.size(), 2u);
  EXPECT_LE(d.parts.size(), 64u);
  EXPECT_LE(d.max_concavity, d.bound);
  expect_valid(l_shape, d);
  EXPECT_LE(sampled_concavity(l_shape, d, 2000), d.max_concavity * (1 + 1e-9));
}

TEST(ConvexDecomposition, AGlassStaysHollow) {
  const TriangleMesh g = glass(32, 8);
  const ConvexDecomposition d = convex_decomposition(g);
  EXPECT_LE(d.parts.size(), 64u);
  EXPECT_GT(d.parts.size(), 4u);  // a solid cylinder would be one
  expect_valid(g, d);
  EXPECT_LE(sampled_concavity(g, d, 2000), d.max_concavity * (1 + 1e-9));
  // The cavity is not filled: its axis, halfway up, lies in no part.
  const geometry::BoundingBox box = geometry::bounding_box(g);
  const Vec3 inside_cavity(box.center().x(), box.center().y(),
                           box.min.z() + 0.7 * (box.max.z() - box.min.z()));
  for (const auto& part : d.parts) EXPECT_GT(height_above(part.hull, inside_cavity), 0);
}

TEST(ConvexDecomposition, AThinWallIsHeldWholeThroughItsThickness) {
  // The wall (1.5 mm) is thinner than the bound (1% of the diagonal, 1.39 mm) allows a part to be: a part can
  // hold both its sides, as wide as the chord over the inner side allows (31°, 12 around the cup). Shells of
  // either side alone would need twice as many, their slabs' depth taken from the bound.
  const TriangleMesh cup = thin_cup(96);
  const ConvexDecomposition d = convex_decomposition(cup);
  EXPECT_LE(d.max_concavity, d.bound);
  EXPECT_LE(d.parts.size(), 24u);
  expect_valid(cup, d);
  EXPECT_LE(sampled_concavity(cup, d, 2000), d.max_concavity * (1 + 1e-9));
  int whole = 0;  // parts holding the wall's outer side and its inner side
  for (const auto& part : d.parts) {
    bool outer = false, inner = false;
    for (std::int32_t t : part.triangles) {
      const auto& v = cup.triangles[std::size_t(t)];
      const Vec3 c = (cup.vertices[v[0]] + cup.vertices[v[1]] + cup.vertices[v[2]]) / 3;
      const Vec3 n = (cup.vertices[v[1]] - cup.vertices[v[0]]).cross(cup.vertices[v[2]] - cup.vertices[v[0]]);
      const double radial = n.normalized().dot(Vec3(c.x(), c.y(), 0).normalized());
      outer |= radial > 0.9, inner |= radial < -0.9;
    }
    whole += outer && inner;
  }
  EXPECT_GE(whole, 10);
}

TEST(ConvexDecomposition, TheScannedMugsPartsHoldItAndTheirConcavityIsAnUpperBound) {
  geometry::RepairReport report;
  const TriangleMesh mug =
      geometry::repair_mesh(io::read_mesh(data_path("ycb_025_mug.obj")).mesh, {}, report);
  const ConvexDecomposition d = convex_decomposition(mug);
  EXPECT_NEAR(d.bound, 0.01 * geometry::bounding_box(mug).diagonal(), 1e-15);
  EXPECT_LE(d.parts.size(), 64u);
  // Its solid bottom ring needs more than 64 parts within 1% (README); the merges down to 64, each measured
  // in full before it is made, keep it within 3% (3.8% when a merge stopped at the next one's cost was made).
  EXPECT_LE(d.max_concavity, 3 * d.bound);
  expect_valid(mug, d);
  EXPECT_LE(sampled_concavity(mug, d, 500), d.max_concavity * (1 + 1e-9));
}

TEST(ConvexDecomposition, APartLimitStopsTheCutsAndSaysHowFarItGot) {
  decomposition::ConvexDecompositionOptions options;
  options.max_parts = 2;
  const TriangleMesh g = glass(32, 8);
  const ConvexDecomposition d = convex_decomposition(g, options);
  EXPECT_LE(d.parts.size(), 2u);
  EXPECT_GT(d.max_concavity, d.bound);
  expect_valid(g, d);
}

TEST(ConvexDecomposition, OneMergeTooManyIsTheLeastStrayingOne) {
  // With one part fewer allowed than the bound needs, the two parts merged are those whose hull strays
  // least: no other pair of neighbours (boxes within the bound of each other), measured here in full, gives
  // a hull closer to the surface (within the search's precision).
  const TriangleMesh g = glass(32, 8);
  const geometry::SurfaceQueries surface(g);
  decomposition::ConvexDecompositionOptions options;
  options.max_parts = 1000;
  const ConvexDecomposition all = convex_decomposition(g, options);
  ASSERT_GT(all.parts.size(), 2u);
  const double precision = 0.01 * all.bound;
  const auto deviation = [&](const TriangleMesh& hull) {
    return decomposition::surface_deviation(hull, surface, precision).upper;
  };
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < all.parts.size(); ++a)
    for (std::size_t b = a + 1; b < all.parts.size(); ++b) {
      const geometry::BoundingBox p = geometry::bounding_box(all.parts[a].hull),
                                  q = geometry::bounding_box(all.parts[b].hull);
      if (((p.min.array() - all.bound) > q.max.array()).any() ||
          ((q.min.array() - all.bound) > p.max.array()).any())
        continue;
      std::vector<Vec3> points = all.parts[a].hull.vertices;
      points.insert(points.end(), all.parts[b].hull.vertices.begin(), all.parts[b].hull.vertices.end());
      least = std::min(least, deviation(geometry::convex_hull_3d(points)));
    }
  options.max_parts = int(all.parts.size()) - 1;
  const ConvexDecomposition one_fewer = convex_decomposition(g, options);
  ASSERT_EQ(one_fewer.parts.size(), all.parts.size() - 1);
  int merged = 0;  // the part that is none of the parts before
  for (const auto& part : one_fewer.parts)
    if (std::none_of(all.parts.begin(), all.parts.end(),
                     [&](const auto& before) { return before.hull.vertices == part.hull.vertices; })) {
      ++merged;
      EXPECT_LE(deviation(part.hull), 1.1 * least + 0.1 * all.bound + precision);
    }
  EXPECT_EQ(merged, 1);
}

TEST(ConvexDecomposition, TheSamePartsForAnyThreadCount) {
  decomposition::ConvexDecompositionOptions options;
  options.max_parts = 6;  // and merges above that
  const TriangleMesh g = glass(32, 8);
  options.threads = 1;
  const ConvexDecomposition one = convex_decomposition(g, options);
  for (int threads : {2, 3}) {
    options.threads = threads;
    const ConvexDecomposition more = convex_decomposition(g, options);
    ASSERT_EQ(more.parts.size(), one.parts.size());
    EXPECT_EQ(more.max_concavity, one.max_concavity);
    for (std::size_t k = 0; k < one.parts.size(); ++k) {
      EXPECT_EQ(more.parts[k].hull.vertices, one.parts[k].hull.vertices) << threads << " threads";
      EXPECT_EQ(more.parts[k].triangles, one.parts[k].triangles);
    }
  }
}

TEST(ConvexDecomposition, SurfaceDeviationBoundsTheDistanceFromAbove) {
  // A unit square 0.3 above the unit cube's top face, and tilted: the farthest corner is known exactly.
  const geometry::SurfaceQueries cube(unit_cube());
  TriangleMesh square;
  square.vertices = {{0, 0, 1.3}, {1, 0, 1.5}, {1, 1, 1.5}, {0, 1, 1.3}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  const auto deviation = decomposition::surface_deviation(square, cube, 1e-4);
  EXPECT_GE(deviation.upper, 0.5);
  EXPECT_LE(deviation.upper, 0.5 + 1e-4 + 0.1 * 0.5);
  EXPECT_NEAR(deviation.deepest.x(), 1.0, 0.05);
}

TEST(ConvexDecomposition, RefusesWhatIsNoSolid) {
  EXPECT_THROW(convex_decomposition(inverted(unit_cube())), Error);
  EXPECT_THROW(convex_decomposition(TriangleMesh{}), Error);
  decomposition::ConvexDecompositionOptions none;
  none.max_parts = 0;
  EXPECT_THROW(convex_decomposition(unit_cube(), none), Error);
}

}  // namespace
}  // namespace graspkit::testing
