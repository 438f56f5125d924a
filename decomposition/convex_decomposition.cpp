#include "convex_decomposition.h"

#include "../common/error.h"
#include "../common/parallel_for.h"
#include "../geometry/convex_hull_3d.h"
#include "../geometry/detail/mesh_topology.h"
#include "../geometry/mass_properties.h"
#include "../geometry/surface_queries.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <queue>
#include <tuple>
#include <unordered_map>

namespace graspkit::decomposition {

using geometry::TriangleMesh;
using geometry::Vec3;

namespace {

constexpr double kInward = 0.3;  // the slab's depth, a fraction of the bound: the rest is the patch's to bend
constexpr double kLeafSize = 8;  // the width of the grid's cells that part the surface into leaves, in bounds
// How closely the search measures a part, a fraction of the bound (each part found is measured to 2% of
// it at the end).
constexpr double kSearchTolerance = 0.1;

// A triangle of the bound's subdivision: its corners, and its centroid's distance to the reference.
struct Patch {
  Vec3 a, b, c;
  int triangle = -1;  // of the surface
  double distance = 0, radius = 0;
  double upper() const { return distance + radius; }
  bool operator<(const Patch& other) const { return upper() < other.upper(); }
};

// A hull face by its corners in a fixed order: the faces a merged hull keeps from the two it joins keep
// the bounds measured for them.
using FaceKey = std::array<double, 9>;
FaceKey face_key(const Vec3& a, const Vec3& b, const Vec3& c) {
  std::array<const Vec3*, 3> corners = {&a, &b, &c};
  std::sort(corners.begin(), corners.end(), [](const Vec3* x, const Vec3* y) {
    return std::lexicographical_compare(x->data(), x->data() + 3, y->data(), y->data() + 3);
  });
  FaceKey key;
  for (std::size_t k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) key[3 * k + std::size_t(i)] = (*corners[k])[i];
  return key;
}
struct FaceKeyHash {
  std::size_t operator()(const FaceKey& key) const {
    std::size_t h = 0;
    for (double x : key) h = h * 1000003u ^ std::hash<double>()(x);
    return h;
  }
};
using FaceBounds = std::unordered_map<FaceKey, double, FaceKeyHash>;

// surface_deviation, starting from the bounds `known` for the faces it has (then not measured again), and
// leaving each face's bound in `bounds`.
SurfaceDeviation measure_deviation(const TriangleMesh& surface, const geometry::SurfaceQueries& reference,
                                   double tolerance, double enough, double give_up,
                                   const std::vector<const FaceBounds*>& known, FaceBounds* bounds);

// A patch of the solid's surface with its slab's hull and how far that hull strays from the surface.
struct Piece {
  std::vector<std::int32_t> triangles;
  TriangleMesh hull;
  SurfaceDeviation deviation;
  geometry::BoundingBox box;  // of the hull
  FaceBounds face_bounds;     // of the hull's faces, as measured
};

bool near(const geometry::BoundingBox& a, const geometry::BoundingBox& b, double gap) {
  return ((a.min.array() - gap) <= b.max.array()).all() && ((b.min.array() - gap) <= a.max.array()).all();
}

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

  const geometry::SurfaceQueries& surface() const { return surface_; }
  double bound() const { return bound_; }

  // The patches of `triangles` that share no vertex (a plane can leave a handle's two ends apart), each
  // hulled and measured up to `give_up`.
  std::vector<Piece> hulled(const std::vector<std::int32_t>& triangles, double tolerance,
                            double give_up = std::numeric_limits<double>::infinity()) const {
    std::vector<Piece> out;
    for (auto& group :
         geometry::detail::vertex_connected_groups(solid_.triangles, triangles, solid_.vertices.size())) {
      Piece& p = out.emplace_back();
      p.triangles = std::move(group);
      std::vector<Vec3> points;
      for (std::int32_t t : p.triangles)
        for (int v : solid_.triangles[t])
          points.push_back(solid_.vertices[v]), points.push_back(solid_.vertices[v] + inward_[v]);
      hull_and_deviation(p, std::move(points), tolerance, give_up, {});
      if (p.hull.empty()) throw Error("a patch of the surface spans no volume");
    }
    return out;
  }

  // The two pieces as one: the hull of their hulls, measured only up to `give_up`.
  Piece merged(const Piece& a, const Piece& b, double give_up) const {
    std::vector<Vec3> points = a.hull.vertices;
    points.insert(points.end(), b.hull.vertices.begin(), b.hull.vertices.end());
    Piece out;
    hull_and_deviation(out, std::move(points), kSearchTolerance * bound_, give_up,
                       {&a.face_bounds, &b.face_bounds});
    if (out.hull.empty()) return out;
    out.triangles = a.triangles;
    out.triangles.insert(out.triangles.end(), b.triangles.begin(), b.triangles.end());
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
        for (Piece& p : hulled(side, std::max(0.1 * piece.deviation.upper, kSearchTolerance * bound_)))
          score = std::max(score, p.deviation.upper), out.push_back(std::move(p));
      if (score < best_score) best_score = score, best = std::move(out);
    }
    return best;
  }

 private:
  void hull_and_deviation(Piece& p, std::vector<Vec3> points, double tolerance, double give_up,
                          const std::vector<const FaceBounds*>& known) const {
    std::sort(points.begin(), points.end(), [](const Vec3& a, const Vec3& b) {
      return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
    });
    points.erase(std::unique(points.begin(), points.end()), points.end());
    p.hull = geometry::convex_hull_3d(points);
    if (p.hull.empty()) return;
    p.box = geometry::bounding_box(p.hull);
    p.deviation = measure_deviation(p.hull, surface_, tolerance, bound_, give_up, known, &p.face_bounds);
  }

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
  std::vector<Vec3> inward_;  // per vertex: the slab's depth against its normal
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

// 1. Leaves: the surface parted by a grid of cells kLeafSize bounds wide and by the axis its normals face
// most (so a thin wall's two sides fall in different leaves, and a box's faces too), each leaf cut further
// until its slab lies within the bound (or no plane parts it).
std::vector<Piece> leaves(const Decomposer& decomposer, const TriangleMesh& solid,
                          const std::vector<std::int32_t>& triangles, ParallelFor& pool) {
  const double bound = decomposer.bound(), cell = kLeafSize * bound;
  std::map<std::array<long, 4>, std::vector<std::int32_t>> cells;
  for (std::int32_t t : triangles) {
    const auto& v = solid.triangles[std::size_t(t)];
    const Vec3 &a = solid.vertices[v[0]], &b = solid.vertices[v[1]], &c = solid.vertices[v[2]];
    const Vec3 centroid = (a + b + c) / 3, normal = (b - a).cross(c - a);
    int axis = 0;
    normal.cwiseAbs().maxCoeff(&axis);
    cells[{long(std::floor(centroid.x() / cell)), long(std::floor(centroid.y() / cell)),
           long(std::floor(centroid.z() / cell)), 2 * axis + (normal[axis] > 0)}]
        .push_back(t);
  }
  // Each cell on its own (cells on the pool's threads), its pieces last in, first cut; the last cell's first.
  std::vector<const std::vector<std::int32_t>*> in_cells;
  for (const auto& [key, in_cell] : cells) in_cells.push_back(&in_cell);
  std::vector<std::vector<Piece>> of_cell(in_cells.size());
  pool.run(in_cells.size(), [&](std::size_t c, int) {
    std::vector<Piece> open = decomposer.hulled(*in_cells[c], kSearchTolerance * bound);
    while (!open.empty()) {
      Piece piece = std::move(open.back());
      open.pop_back();
      std::vector<Piece> sides;
      if (piece.deviation.upper > bound) sides = decomposer.cut(piece);
      if (sides.empty()) {
        of_cell[c].push_back(std::move(piece));
        continue;
      }
      for (Piece& side : sides) open.push_back(std::move(side));
    }
  });
  std::vector<Piece> done;
  for (auto in = of_cell.rbegin(); in != of_cell.rend(); ++in)
    for (Piece& leaf : *in) done.push_back(std::move(leaf));
  return done;
}

// The triangle straight across the material from each triangle, within `reach` (-1 where none): the other
// side of a thin wall.
std::vector<std::int32_t> across_the_material(const geometry::SurfaceQueries& surface, double reach) {
  const TriangleMesh& mesh = surface.mesh();
  std::vector<std::int32_t> out(mesh.triangles.size(), -1);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& v = mesh.triangles[t];
    const Vec3 centroid = (mesh.vertices[v[0]] + mesh.vertices[v[1]] + mesh.vertices[v[2]]) / 3;
    const Vec3& n = surface.normal(int(t));
    if (n.isZero()) continue;
    if (const auto hit = surface.first_hit(centroid - 1e-6 * reach * n, -n, reach))
      if (hit->triangle != int(t)) out[t] = hit->triangle;
  }
  return out;
}

// The leaves next to each leaf: sharing a vertex, or straight across the material (the two sides of a thin
// wall, so that a part can hold it whole through its thickness: wider than either side's shell could be,
// and solid where a finger pushes).
std::vector<std::vector<int>> leaf_neighbours(const Decomposer& decomposer,
                                              const std::vector<Piece>& leaves) {
  const TriangleMesh& mesh = decomposer.surface().mesh();
  std::vector<int> leaf_of(mesh.triangles.size(), -1);
  std::vector<std::vector<int>> at_vertex(mesh.vertices.size()), out(leaves.size());
  for (std::size_t l = 0; l < leaves.size(); ++l)
    for (std::int32_t t : leaves[l].triangles) {
      leaf_of[std::size_t(t)] = int(l);
      for (int v : mesh.triangles[std::size_t(t)]) at_vertex[std::size_t(v)].push_back(int(l));
    }
  for (const auto& here : at_vertex)
    for (int a : here)
      for (int b : here) out[std::size_t(a)].push_back(b);
  const std::vector<std::int32_t> across = across_the_material(decomposer.surface(), 2 * decomposer.bound());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (const std::int32_t u = across[t]; u >= 0 && leaf_of[t] >= 0 && leaf_of[std::size_t(u)] >= 0) {
      out[std::size_t(leaf_of[t])].push_back(leaf_of[std::size_t(u)]);
      out[std::size_t(leaf_of[std::size_t(u)])].push_back(leaf_of[t]);
    }
  for (std::size_t l = 0; l < leaves.size(); ++l) {
    auto& n = out[l];
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
    n.erase(std::remove(n.begin(), n.end(), int(l)), n.end());
  }
  return out;
}

// 2. Parts grown from the leaves, one after the other: from a seed leaf, each leaf next to the part joins
// it, the nearest to the seed first, when the part's hull stays within the bound with it. The next seed is
// a leaf left over next to the part just grown, so the parts follow each other around a ring the way a
// saw would cut it, each as large as the bound allows. (Trying the next few leaves at once on two threads,
// those after the first that joined tried again, was no faster on the mug: 2.96 s against 2.81 s.)
std::vector<Piece> grow_parts(const Decomposer& decomposer, const std::vector<Piece>& leaves) {
  const double bound = decomposer.bound();
  const std::vector<std::vector<int>> next = leaf_neighbours(decomposer, leaves);
  std::vector<char> taken(leaves.size(), 0);
  std::vector<Piece> parts;
  std::vector<int> last;  // the leaves of the part grown last
  std::size_t first_left = 0;
  for (std::size_t left = leaves.size(); left > 0;) {
    int seed = -1;
    for (int m : last)
      for (int n : next[std::size_t(m)])
        if (!taken[std::size_t(n)] && (seed < 0 || n < seed)) seed = n;
    if (seed < 0) {
      while (taken[first_left]) ++first_left;
      seed = int(first_left);
    }
    const Vec3 origin = leaves[std::size_t(seed)].box.center();
    const auto farther = [&](int a, int b) {
      return std::make_pair((leaves[std::size_t(a)].box.center() - origin).squaredNorm(), a) >
             std::make_pair((leaves[std::size_t(b)].box.center() - origin).squaredNorm(), b);
    };
    Piece part = leaves[std::size_t(seed)];
    std::vector<int> members = {seed}, frontier;
    std::vector<char> seen(leaves.size(), 0);
    seen[std::size_t(seed)] = 1;
    const auto reach_from = [&](int l) {
      for (int n : next[std::size_t(l)])
        if (!seen[std::size_t(n)] && !taken[std::size_t(n)]) {
          seen[std::size_t(n)] = 1;
          frontier.push_back(n);
          std::push_heap(frontier.begin(), frontier.end(), farther);
        }
    };
    reach_from(seed);
    while (!frontier.empty()) {
      std::pop_heap(frontier.begin(), frontier.end(), farther);
      const int l = frontier.back();
      frontier.pop_back();
      Piece grown = decomposer.merged(part, leaves[std::size_t(l)], bound);
      if (grown.hull.empty() || grown.deviation.upper > bound) continue;
      part = std::move(grown);
      members.push_back(l);
      reach_from(l);
    }
    for (int m : members) taken[std::size_t(m)] = 1;
    left -= members.size();
    parts.push_back(std::move(part));
    last = std::move(members);
  }
  return parts;
}

// 3. Neighbouring parts (hulls within the bound of each other) merged while there are more than
// `max_parts`, the least-straying merge first: those that growing one after the other left apart within
// the bound come first. Merges are measured lazily: each is queued at a lower bound of its cost (0 at first),
// measured when it reaches the front only as far as the next merge's cost, and queued again at the distance
// that found when it stopped there.
void merge_parts(const Decomposer& decomposer, std::vector<Piece>& parts, std::size_t max_parts,
                 ParallelFor& pool) {
  const double bound = decomposer.bound();
  std::vector<std::optional<Piece>> pieces(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) pieces[i] = std::move(parts[i]);
  struct Merge {
    double cost;
    int a, b;
    std::optional<Piece> piece;  // once measured in full
  };
  const auto later = [](const Merge& x, const Merge& y) {  // a heap on this order pops the cheapest first
    return std::tie(x.cost, x.a, x.b) > std::tie(y.cost, y.a, y.b);
  };
  std::vector<Merge> queue;
  const auto push = [&](Merge m) {
    queue.push_back(std::move(m));
    std::push_heap(queue.begin(), queue.end(), later);
  };
  const auto propose = [&](int a, int b) {
    const Piece &pa = *pieces[std::size_t(a)], &pb = *pieces[std::size_t(b)];
    if (near(pa.box, pb.box, bound)) push({0.0, std::min(a, b), std::max(a, b), std::nullopt});
  };
  for (std::size_t a = 0; a < pieces.size(); ++a)
    for (std::size_t b = a + 1; b < pieces.size(); ++b) propose(int(a), int(b));
  std::size_t alive = pieces.size();
  const auto alive_pair = [&](const Merge& m) {
    return pieces[std::size_t(m.a)] && pieces[std::size_t(m.b)];
  };
  std::vector<Merge> batch;
  while (!queue.empty() && alive > max_parts) {
    std::pop_heap(queue.begin(), queue.end(), later);
    Merge m = std::move(queue.back());
    queue.pop_back();
    if (!alive_pair(m)) continue;  // one of them merged since
    if (!m.piece) {
      // It and the unmeasured joins after it, one a thread, each measured as far as the cost of the join
      // after them; those found dearer come back with that lower bound. A join is made only once measured in
      // full at the front, so the joins made are the same for any number of threads.
      batch.assign(1, std::move(m));
      while (int(batch.size()) < pool.threads() && !queue.empty() && !queue.front().piece) {
        std::pop_heap(queue.begin(), queue.end(), later);
        if (alive_pair(queue.back())) batch.push_back(std::move(queue.back()));
        queue.pop_back();
      }
      const double next = queue.empty() ? std::numeric_limits<double>::infinity() : queue.front().cost;
      std::vector<Piece> merged(batch.size());
      pool.run(batch.size(), [&](std::size_t k, int) {
        merged[k] =
            decomposer.merged(*pieces[std::size_t(batch[k].a)], *pieces[std::size_t(batch[k].b)], next);
      });
      for (std::size_t k = 0; k < batch.size(); ++k) {
        if (merged[k].hull.empty()) continue;
        const double found = merged[k].deviation.found;
        if (found > next)  // stopped there: a lower bound, measured again when it comes back to the front
          push({found, batch[k].a, batch[k].b, std::nullopt});
        else
          push({found, batch[k].a, batch[k].b, std::move(merged[k])});
      }
      continue;
    }
    pieces[std::size_t(m.a)].reset();
    pieces[std::size_t(m.b)].reset();
    pieces.push_back(std::move(*m.piece));
    --alive;
    for (int other = 0; other + 1 < int(pieces.size()); ++other)
      if (pieces[std::size_t(other)]) propose(other, int(pieces.size()) - 1);
  }
  parts.clear();
  for (auto& p : pieces)
    if (p) parts.push_back(std::move(*p));
}

// Each face's bound: the largest of its patches left open.
FaceBounds bounds_left(const TriangleMesh& surface, std::priority_queue<Patch> open) {
  std::vector<double> face_bound(surface.triangles.size(), 0.0);
  for (; !open.empty(); open.pop())
    face_bound[std::size_t(open.top().triangle)] =
        std::max(face_bound[std::size_t(open.top().triangle)], open.top().upper());
  FaceBounds out;
  for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
    const auto& v = surface.triangles[t];
    out[face_key(surface.vertices[v[0]], surface.vertices[v[1]], surface.vertices[v[2]])] = face_bound[t];
  }
  return out;
}

SurfaceDeviation measure_deviation(const TriangleMesh& surface, const geometry::SurfaceQueries& reference,
                                   double tolerance, double enough, double give_up,
                                   const std::vector<const FaceBounds*>& known, FaceBounds* bounds) {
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
    // plane: a hull face on a flat stretch of the surface is done at once. That is a bound, not a distance
    // found (another triangle may be nearer to a corner), so it tightens the patch's bound only.
    const auto found = [&](const Vec3& point, const geometry::ClosestPoint& there) {
      if (there.distance <= lower) return;
      lower = there.distance;
      out.deepest = point;
      out.nearest = there.point;
      out.normal = (b - a).cross(c - a).normalized();
    };
    found(centroid, nearest);
    Vec3 farthest_corner;
    if (const double flat = within_triangle(reference, nearest.triangle, {a, b, c}, farthest_corner);
        flat >= 0) {
      p.radius = std::min(p.radius, std::max(0.0, flat - p.distance));
      if (flat > lower) found(farthest_corner, reference.closest(farthest_corner, hint));
    }
    open.push(p);
  };
  for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
    const auto& v = surface.triangles[t];
    const Vec3 &a = surface.vertices[v[0]], &b = surface.vertices[v[1]], &c = surface.vertices[v[2]];
    const auto bounded = [&] {
      if (known.empty()) return false;
      const FaceKey key = face_key(a, b, c);
      for (const FaceBounds* faces : known)
        if (const auto bound = faces->find(key); bound != faces->end()) {
          open.push(Patch{a, b, c, int(t), 0, bound->second});  // bounded before, not measured: no lower
          return true;
        }
      return false;
    };
    if (!bounded()) push(a, b, c, int(t));
  }
  constexpr std::size_t kMaxPatches = 50000;  // then the bound is the largest left: looser, still a bound
  std::size_t patches = open.size();
  while (!open.empty()) {
    const Patch p = open.top();
    // Within `enough` the bound is worth proving; beyond it, precision relative to the distance will do.
    const double slack = lower > enough ? tolerance + 0.1 * lower : tolerance;
    if (p.upper() <= std::max(enough, lower + slack) || patches > kMaxPatches || lower > give_up) break;
    open.pop();
    // Halved across its longest side: a sliver (a hull face along a whole wall) becomes no thinner, so its
    // pieces shrink as fast as a fat triangle's.
    const double ab = (p.b - p.a).squaredNorm(), bc = (p.c - p.b).squaredNorm(),
                 ca = (p.a - p.c).squaredNorm();
    const auto [u, v, w] = ab >= bc && ab >= ca ? std::tie(p.a, p.b, p.c)
                           : bc >= ca           ? std::tie(p.b, p.c, p.a)
                                                : std::tie(p.c, p.a, p.b);
    const Vec3 middle = (u + v) / 2;
    push(u, middle, w, p.triangle);
    push(middle, v, w, p.triangle);
    patches += 2;
  }
  out.found = std::max(lower, 0.0);
  out.upper = open.empty() ? out.found : std::max(open.top().upper(), lower);
  if (bounds) *bounds = bounds_left(surface, std::move(open));
  return out;
}

}  // namespace

SurfaceDeviation surface_deviation(const TriangleMesh& surface, const geometry::SurfaceQueries& reference,
                                   double tolerance, double enough, double give_up) {
  return measure_deviation(surface, reference, tolerance, enough, give_up, {}, nullptr);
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
  // A connected piece of the surface whose hull lies within the bound is a part (a box, a ball); the rest
  // is grown from leaves.
  std::vector<std::int32_t> all(solid.triangles.size()), rest;
  std::iota(all.begin(), all.end(), 0);
  std::vector<Piece> parts;
  for (Piece& component : decomposer.hulled(all, kSearchTolerance * out.bound, out.bound)) {
    if (component.deviation.upper <= out.bound)
      parts.push_back(std::move(component));
    else
      rest.insert(rest.end(), component.triangles.begin(), component.triangles.end());
  }
  std::optional<ParallelFor> own_pool;
  ParallelFor& pool = options.pool ? *options.pool : own_pool.emplace(options.threads);
  for (Piece& part : grow_parts(decomposer, leaves(decomposer, solid, rest, pool)))
    parts.push_back(std::move(part));
  merge_parts(decomposer, parts, std::size_t(options.max_parts), pool);
  pool.run(parts.size(), [&](std::size_t k, int) {
    // Measured again, to 2% of the bound, from the bounds the search proved.
    parts[k].deviation =
        measure_deviation(parts[k].hull, surface, 0.02 * out.bound, out.bound,
                          std::numeric_limits<double>::infinity(), {&parts[k].face_bounds}, nullptr);
  });
  for (Piece& part : parts) {
    out.max_concavity = std::max(out.max_concavity, part.deviation.upper);
    out.parts.push_back({std::move(part.hull), part.deviation.upper, std::move(part.triangles)});
  }
  return out;
}

}  // namespace graspkit::decomposition
