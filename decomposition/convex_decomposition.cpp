#include "convex_decomposition.h"

#include "../common/error.h"
#include "../geometry/convex_hull_3d.h"
#include "../geometry/detail/mesh_topology.h"
#include "../geometry/mass_properties.h"
#include "../geometry/surface_queries.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <numeric>
#include <queue>

namespace graspkit::decomposition {

using geometry::TriangleMesh;
using geometry::Vec3;

namespace {

constexpr double kInward = 0.3;  // the slab's depth, a fraction of the bound: the rest is the patch's to bend

// A triangle of the bound's subdivision: its corners, and its centroid's distance to the reference.
struct Patch {
  Vec3 a, b, c;
  int triangle = -1;  // of the surface
  double distance = 0, radius = 0;
  double upper() const { return distance + radius; }
  bool operator<(const Patch& other) const { return upper() < other.upper(); }
};

// A patch of the solid's surface with its slab's hull and how far that hull strays from the surface.
struct Piece {
  std::vector<std::int32_t> triangles;
  TriangleMesh hull;
  SurfaceDeviation deviation;
};

class Decomposer {
 public:
  Decomposer(const TriangleMesh& solid, const geometry::SurfaceQueries& surface, double bound)
      : solid_(solid), surface_(surface), bound_(bound), inward_(solid.vertices.size(), Vec3::Zero()) {
    // Area-weighted vertex normals: the slab's inner side is the patch moved against them.
    for (const auto& t : solid.triangles) {
      const Vec3 n =
          (solid.vertices[t[1]] - solid.vertices[t[0]]).cross(solid.vertices[t[2]] - solid.vertices[t[0]]);
      for (int k = 0; k < 3; ++k) inward_[t[k]] -= n;
    }
    for (Vec3& n : inward_) n = n.norm() > 0 ? Vec3(kInward * bound * n.normalized()) : Vec3::Zero();
  }

  // The patches of `triangles` that share no vertex (a plane can leave a handle's two ends apart), each
  // hulled.
  std::vector<Piece> hulled(const std::vector<std::int32_t>& triangles, double tolerance) const {
    geometry::detail::DisjointSets connected(solid_.vertices.size());
    for (std::int32_t t : triangles) {
      const auto& v = solid_.triangles[t];
      connected.unite(std::size_t(v[0]), std::size_t(v[1]));
      connected.unite(std::size_t(v[0]), std::size_t(v[2]));
    }
    std::vector<int> piece_of(solid_.vertices.size(), -1);
    std::vector<Piece> out;
    for (std::int32_t t : triangles) {
      int& p = piece_of[connected.find(std::size_t(solid_.triangles[t][0]))];
      if (p < 0) p = int(out.size()), out.emplace_back();
      out[p].triangles.push_back(t);
    }
    for (Piece& p : out) {
      std::vector<Vec3> points;
      for (std::int32_t t : p.triangles)
        for (int v : solid_.triangles[t])
          points.push_back(solid_.vertices[v]), points.push_back(solid_.vertices[v] + inward_[v]);
      std::sort(points.begin(), points.end(), [](const Vec3& a, const Vec3& b) {
        return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
      });
      points.erase(std::unique(points.begin(), points.end()), points.end());
      p.hull = geometry::convex_hull_3d(points);
      if (p.hull.empty()) throw Error("a patch of the surface spans no volume");
      p.deviation = surface_deviation(p.hull, surface_, tolerance, bound_);
    }
    return out;
  }

  // The patches of `piece` on either side of a plane square to the direction its normals turn most, whichever
  // way they face (a strip of a cylinder is cut across its arc, a thin wall's two sides stay together), at
  // the median of its triangles along it; along its longest extent when its normals hardly turn. Empty when
  // no plane parts its triangles.
  std::vector<Piece> cut(const Piece& piece) const {
    Vec3 mean_point = Vec3::Zero();
    double total = 0;
    for (std::int32_t t : piece.triangles) {
      const double area = area_normal(t).norm();
      mean_point += area * centroid(t), total += area;
    }
    if (!(total > 0)) return {};
    mean_point /= total;
    Eigen::Matrix3d facing = Eigen::Matrix3d::Zero(), spread = Eigen::Matrix3d::Zero();
    for (std::int32_t t : piece.triangles) {
      const Vec3 n = area_normal(t);
      const double area = n.norm();
      if (!(area > 0)) continue;
      const Vec3 dp = centroid(t) - mean_point;
      facing += n * n.transpose() / area;
      spread += area * dp * dp.transpose();
    }
    // The normals' main direction is the largest eigenvector of `facing`; the next is where they turn.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> normals(facing), extent(spread);
    const Vec3 direction = normals.eigenvalues()(1) > 0.01 * total ? normals.eigenvectors().col(1)
                                                                   : extent.eigenvectors().col(2);
    std::vector<std::pair<double, std::int32_t>> along;
    for (std::int32_t t : piece.triangles) along.push_back({direction.dot(centroid(t)), t});
    std::sort(along.begin(), along.end());
    // Candidates: the median plane, and planes through the concave spot (the surface point nearest to the
    // hull's farthest point) square to the normals' main directions, where an L's two legs meet.
    std::vector<std::pair<Vec3, double>> planes = {{direction, along[along.size() / 2].first}};
    for (const Vec3& n :
         {Vec3(normals.eigenvectors().col(2)), Vec3(normals.eigenvectors().col(1)), direction})
      planes.push_back({n, n.dot(piece.deviation.nearest)});
    std::vector<std::array<std::vector<std::int32_t>, 2>> partitions;
    for (const auto& [normal, offset] : planes) {
      partitions.emplace_back();
      for (std::int32_t t : piece.triangles)
        partitions.back()[normal.dot(centroid(t)) >= offset].push_back(t);
    }
    if (along.size() >= 2) {  // halves in that order, even where centroids tie: a patch can always be split
      partitions.emplace_back();
      for (std::size_t i = 0; i < along.size(); ++i)
        partitions.back()[i >= along.size() / 2].push_back(along[i].second);
    }
    double best_score = std::numeric_limits<double>::infinity();
    std::vector<Piece> best;
    for (const auto& sides : partitions) {
      if (sides[0].empty() || sides[1].empty()) continue;
      std::vector<Piece> out;
      double score = 0;
      for (const auto& side : sides)
        for (Piece& p : hulled(side, 0.1 * piece.deviation.upper))
          score = std::max(score, p.deviation.upper), out.push_back(std::move(p));
      if (score < best_score) best_score = score, best = std::move(out);
    }
    for (Piece& p : best) p.deviation = surface_deviation(p.hull, surface_, 0.02 * bound_, bound_);
    return best;
  }

 private:
  Vec3 area_normal(std::int32_t t) const {
    const auto& v = solid_.triangles[t];
    return 0.5 * (solid_.vertices[v[1]] - solid_.vertices[v[0]])
                     .cross(solid_.vertices[v[2]] - solid_.vertices[v[0]]);
  }
  Vec3 centroid(std::int32_t t) const {
    const auto& v = solid_.triangles[t];
    return (solid_.vertices[v[0]] + solid_.vertices[v[1]] + solid_.vertices[v[2]]) / 3;
  }

  const TriangleMesh& solid_;
  const geometry::SurfaceQueries& surface_;
  double bound_;
  std::vector<Vec3> inward_;  // per vertex: half the bound against its normal
};

// The largest distance of `corners` from the plane of the reference's triangle `t` when each projects into
// the triangle (then every point of their hull is at most that far from the surface), or -1;
// `farthest_corner` is where it is.
double within_triangle(const geometry::SurfaceQueries& reference, int t, const std::array<Vec3, 3>& corners,
                       Vec3& farthest_corner) {
  if (t < 0) return -1;
  const auto& v = reference.mesh().triangles[std::size_t(t)];
  const Vec3 &a = reference.mesh().vertices[v[0]], &b = reference.mesh().vertices[v[1]],
             &c = reference.mesh().vertices[v[2]];
  const Vec3 n = (b - a).cross(c - a);
  const double twice_area = n.norm();
  if (!(twice_area > 0)) return -1;
  const Vec3 unit = n / twice_area;
  double farthest = -1;
  for (const Vec3& p : corners) {
    const double height = unit.dot(p - a);
    const Vec3 q = p - height * unit;
    // Barycentric coordinates of the projection, with a little slack for rounding.
    const double wa = unit.dot((b - q).cross(c - q)) / twice_area,
                 wb = unit.dot((c - q).cross(a - q)) / twice_area;
    if (wa < -1e-12 || wb < -1e-12 || 1 - wa - wb < -1e-12) return -1;
    if (std::abs(height) > farthest) farthest = std::abs(height), farthest_corner = p;
  }
  return farthest;
}

}  // namespace

SurfaceDeviation surface_deviation(const TriangleMesh& surface, const geometry::SurfaceQueries& reference,
                                   double tolerance, double enough) {
  SurfaceDeviation out;
  double lower = -1;
  std::priority_queue<Patch> open;
  int hint = -1;
  const auto push = [&](const Vec3& a, const Vec3& b, const Vec3& c, int triangle) {
    Patch p{a, b, c, triangle};
    const Vec3 centroid = (a + b + c) / 3;
    p.radius = std::max({(a - centroid).norm(), (b - centroid).norm(), (c - centroid).norm()});
    const geometry::ClosestPoint nearest = reference.closest(centroid, hint);
    hint = nearest.triangle;
    p.distance = nearest.distance;
    // A patch whose corners project into the nearest triangle lies within their largest distance from its
    // plane: a hull face on a flat stretch of the surface is done at once.
    Vec3 deepest = centroid;
    if (const double flat = within_triangle(reference, nearest.triangle, {a, b, c}, deepest); flat >= 0)
      p.distance = std::max(p.distance, flat), p.radius = 0;
    if (p.distance > lower) {
      lower = p.distance;
      out.deepest = deepest;
      out.nearest = nearest.point;
      out.normal = (b - a).cross(c - a).normalized();
    }
    open.push(p);
  };
  for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
    const auto& v = surface.triangles[t];
    push(surface.vertices[v[0]], surface.vertices[v[1]], surface.vertices[v[2]], int(t));
  }
  constexpr std::size_t kMaxPatches = 50000;  // then the bound is the largest left: looser, still a bound
  std::size_t patches = open.size();
  while (!open.empty()) {
    const Patch p = open.top();
    if (p.upper() <= std::max(enough, lower + tolerance + 0.1 * lower) || patches > kMaxPatches) break;
    open.pop();
    const Vec3 ab = (p.a + p.b) / 2, bc = (p.b + p.c) / 2, ca = (p.c + p.a) / 2;
    push(p.a, ab, ca, p.triangle);
    push(ab, p.b, bc, p.triangle);
    push(ca, bc, p.c, p.triangle);
    push(ab, bc, ca, p.triangle);
    patches += 4;
  }
  out.upper = open.empty() ? std::max(lower, 0.0) : std::max(open.top().upper(), lower);
  return out;
}

ConvexDecomposition convex_decomposition(const TriangleMesh& solid,
                                         const ConvexDecompositionOptions& options) {
  if (solid.empty() || !(geometry::mass_properties(solid).volume > 0))
    throw Error("the object encloses no positive volume: it must be a closed, outward solid");
  if (options.max_parts < 1) throw Error("a convex decomposition needs at least one part");
  if (!(options.max_concavity >= 0)) throw Error("the concavity bound must be a length >= 0");
  const geometry::SurfaceQueries surface(solid);
  ConvexDecomposition out;
  out.bound =
      options.max_concavity > 0 ? options.max_concavity : 0.01 * geometry::bounding_box(solid).diagonal();
  const Decomposer decomposer(solid, surface, out.bound);

  // The patch that strays farthest is cut first, so a part limit stops on the best parts it allows.
  const auto strays_less = [](const Piece& a, const Piece& b) {
    return a.deviation.upper < b.deviation.upper;
  };
  std::vector<std::int32_t> all(solid.triangles.size());
  std::iota(all.begin(), all.end(), 0);
  std::vector<Piece> open = decomposer.hulled(all, 0.02 * out.bound), done;
  std::make_heap(open.begin(), open.end(), strays_less);
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), strays_less);
    Piece piece = std::move(open.back());
    open.pop_back();
    const std::size_t parts = open.size() + done.size() + 1;
    std::vector<Piece> sides;
    if (piece.deviation.upper > out.bound && parts < std::size_t(options.max_parts))
      sides = decomposer.cut(piece);
    if (sides.empty() || parts - 1 + sides.size() > std::size_t(options.max_parts)) {
      done.push_back(std::move(piece));  // within the bound, at the limit, or no plane parts it
      continue;
    }
    for (Piece& side : sides) {
      open.push_back(std::move(side));
      std::push_heap(open.begin(), open.end(), strays_less);
    }
  }
  for (Piece& piece : done) {
    out.max_concavity = std::max(out.max_concavity, piece.deviation.upper);
    out.parts.push_back({std::move(piece.hull), piece.deviation.upper, std::move(piece.triangles)});
  }
  return out;
}

}  // namespace graspkit::decomposition
