#include "triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

namespace graspkit::geometry::detail {
namespace {

constexpr int kLeafSize = 4;

// Ericson, Real-Time Collision Detection §5.1.5: the point of triangle abc nearest p, by Voronoi regions.
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1 / (va + vb + vc);
  if (!std::isfinite(denom)) return a;  // a collapsed triangle: its corners and edges were tried above
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

// Where the ray c + t·u first enters the cylinder of radius r around segment pq, between its end planes.
double ray_cylinder(const Vec3& c, const Vec3& u, const Vec3& p, const Vec3& q, double r, double limit) {
  const Vec3 d = q - p, m = c - p;
  const double dd = d.squaredNorm(), md = m.dot(d), nd = u.dot(d), mn = m.dot(u);
  const double a = dd - nd * nd, k = m.squaredNorm() - r * r, cc = dd * k - md * md, b = dd * mn - nd * md;
  if (!(a > 1e-300)) return std::numeric_limits<double>::infinity();  // parallel: the end balls decide
  const double disc = b * b - a * cc;
  if (disc < 0) return std::numeric_limits<double>::infinity();
  const double t = (-b - std::sqrt(disc)) / a;
  if (t < 0 || t > limit) return std::numeric_limits<double>::infinity();
  const double s = md + t * nd;
  return s >= 0 && s <= dd ? t : std::numeric_limits<double>::infinity();
}

// The first t in [0, limit] at which the ball of radius r at c + t·u touches triangle abc: the ray against
// the triangle grown by r (its two offset faces, the cylinders around its edges, the balls at its corners).
double sweep_ball(const Vec3& c, const Vec3& u, double r, const Vec3& a, const Vec3& b, const Vec3& v,
                  double limit) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  Vec3 n = (b - a).cross(v - a);
  const double length = n.norm();
  double best = kNever;
  if (length > 0) {
    n /= length;
    const double height = n.dot(c - a), side = height >= 0 ? 1.0 : -1.0, closing = side * n.dot(u);
    const double gap = side * height - r;  // of the ball from the triangle's plane
    if (gap > 0) {
      // Clear of the plane: the ball can only touch the triangle once it reaches the plane, on the face first
      // when it lands inside it.
      if (closing >= 0 || gap > -closing * limit) return kNever;
      const double t = gap / -closing;
      const Vec3 x = c + t * u - side * r * n;  // where the ball meets the plane
      if ((closest_on_triangle(x, a, b, v) - x).squaredNorm() <= 1e-24 * (1 + x.squaredNorm())) return t;
    } else if ((closest_on_triangle(c, a, b, v) - c).squaredNorm() <= r * r) {
      return 0;
    }
  } else if ((closest_on_triangle(c, a, b, v) - c).squaredNorm() <= r * r) {
    return 0;
  }
  const Vec3* corners[3] = {&a, &b, &v};
  for (int e = 0; e < 3; ++e) {
    best = std::min(best, ray_cylinder(c, u, *corners[e], *corners[(e + 1) % 3], r, std::min(best, limit)));
    best = std::min(best, ray_ball_entry(c, u, *corners[e], r, std::min(best, limit)));
  }
  return best;
}

double box_distance2(const Vec3& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

// Slab test of the box [lo, hi] grown by `radius` against the ray origin + t·unit (`inverse` its
// componentwise inverse), 0 ≤ t ≤ limit: the entry distance, infinity when it misses. The grown box holds
// the box's Minkowski sum with the ball, so this is no later than the ball's first touch of anything inside.
double box_entry(const Eigen::Vector3d& box_lo, const Eigen::Vector3d& box_hi, double radius,
                 const Vec3& origin, const Vec3& inverse, double limit) {
  double t0 = 0, t1 = limit;
  for (int k = 0; k < 3; ++k) {
    const double lo = box_lo[k] - radius, hi = box_hi[k] + radius;
    double a = (lo - origin[k]) * inverse[k], b = (hi - origin[k]) * inverse[k];
    if (a > b) std::swap(a, b);
    if (!(a <= t1 && b >= t0)) {
      if (std::isnan(a) || std::isnan(b)) {  // a zero direction component on the slab's boundary plane
        if (origin[k] < lo || origin[k] > hi) return std::numeric_limits<double>::infinity();
        continue;
      }
      return std::numeric_limits<double>::infinity();
    }
    t0 = std::max(t0, a), t1 = std::min(t1, b);
  }
  return t0;
}

}  // namespace

void TriangleBvh::build(const TriangleMesh& mesh) {
  const int n = int(mesh.triangles.size());
  Array<Vec3> centroids(n);
  for (int t = 0; t < n; ++t) {
    const Triangle& tri = mesh.triangles[t];
    centroids[t] = (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
  }
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  nodes_.clear();
  nodes_.reserve(2 * (n / kLeafSize + 1));
  triangles_.clear();
  triangles_.reserve(n);
  // Corners first by mesh index; rearranged into leaf order once the tree is built.
  for (const Triangle& tri : mesh.triangles)
    triangles_.push_back({mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]});
  build_node(0, n, centroids);
  Array<Corners> ordered(n);
  position_.resize(n);
  for (int k = 0; k < n; ++k) {
    ordered[k] = triangles_[order_[k]];
    position_[order_[k]] = k;
  }
  triangles_.swap(ordered);
}

int TriangleBvh::build_node(int first, int count, const Array<Vec3>& centroids) {
  const int index = int(nodes_.size());
  nodes_.push_back({});
  if (count <= kLeafSize) {
    Eigen::AlignedBox3d box;
    for (int k = first; k < first + count; ++k) {
      const Corners& t = triangles_[order_[k]];
      box.extend(t.a), box.extend(t.b), box.extend(t.c);
    }
    nodes_[index].lo = box.min();
    nodes_[index].hi = box.max();
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  // Split at the median centroid along the axis where the centroids spread most; the box is the children's.
  Vec3 lo = centroids[order_[first]], hi = lo;
  for (int k = first + 1; k < first + count; ++k) {
    lo = lo.cwiseMin(centroids[order_[k]]);
    hi = hi.cwiseMax(centroids[order_[k]]);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                   [&](int a, int b) { return centroids[a][axis] < centroids[b][axis]; });
  build_node(first, half, centroids);
  const int right = build_node(first + half, count - half, centroids);
  Node& node = nodes_[index];
  node.right = right;
  node.lo = nodes_[index + 1].lo.cwiseMin(nodes_[right].lo);
  node.hi = nodes_[index + 1].hi.cwiseMax(nodes_[right].hi);
  return index;
}

ClosestPoint TriangleBvh::closest(const Vec3& p, int hint) const {
  ClosestPoint best;
  double best2 = std::numeric_limits<double>::infinity();
  const auto visit = [&](int k) {
    const Corners& t = triangles_[k];
    const Vec3 q = closest_on_triangle(p, t.a, t.b, t.c);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best2) best2 = d2, best.point = q, best.triangle = order_[k];
  };
  if (hint >= 0) visit(position_[hint]);
  int stack[64], top = 0;
  stack[top++] = 0;
  while (top) {
    const Node& node = nodes_[stack[--top]];
    if (box_distance2(p, node.lo, node.hi) >= best2) continue;
    if (node.count) {
      for (int k = node.first; k < node.first + node.count; ++k) visit(k);
      continue;
    }
    const int near = int(&node - nodes_.data()) + 1, far = node.right;
    // Push the farther child first so the nearer one is searched first and shrinks the radius.
    if (box_distance2(p, nodes_[near].lo, nodes_[near].hi) <=
        box_distance2(p, nodes_[far].lo, nodes_[far].hi)) {
      stack[top++] = far;
      stack[top++] = near;
    } else {
      stack[top++] = near;
      stack[top++] = far;
    }
  }
  best.distance = std::sqrt(best2);
  return best;
}

std::pair<double, int> TriangleBvh::clearance_bound(const Vec3& p, double radius, double slack, int hint,
                                                    double enough) const {
  // Best first by box distance: every triangle not yet seen lies in a queued box, so the nearest queued box's
  // distance bounds the distance to them from below; stop once that bound is within the slack of the best
  // seen. From each box taken, the search walks down to a leaf by the nearer child and queues only the
  // farther ones (squared distances: the heap's order is the same).
  double best = std::numeric_limits<double>::infinity(), best2 = best;
  int best_triangle = -1;
  const auto visit = [&](int k) {
    const Corners& t = triangles_[k];
    const double d2 = (closest_on_triangle(p, t.a, t.b, t.c) - p).squaredNorm();
    if (d2 < best2) best2 = d2, best_triangle = order_[k];
  };
  if (hint >= 0) visit(position_[hint]);
  struct Entry {
    double distance2;
    int node;
    bool operator>(const Entry& o) const { return distance2 > o.distance2; }
  };
  constexpr int kFrontier = 256;
  Entry heap[kFrontier];
  int size = 0;
  heap[size++] = {box_distance2(p, nodes_[0].lo, nodes_[0].hi), 0};
  while (size > 0) {
    std::pop_heap(heap, heap + size, std::greater<Entry>());
    const Entry e = heap[--size];
    if (e.distance2 >= best2) break;  // nothing nearer is left: `best` is exact
    best = std::sqrt(best2);
    const double lower = std::sqrt(e.distance2);
    if (lower - radius >= enough || (best - radius > 0 && lower - radius >= (1 - slack) * (best - radius)))
      return {lower - radius, best_triangle};
    int index = e.node;
    while (index >= 0 && !nodes_[index].count) {
      const int near = index + 1, far = nodes_[index].right;
      double near2 = box_distance2(p, nodes_[near].lo, nodes_[near].hi),
             far2 = box_distance2(p, nodes_[far].lo, nodes_[far].hi);
      int a = near, b = far;
      if (far2 < near2) std::swap(a, b), std::swap(near2, far2);
      if (far2 < best2) {
        if (size + 1 > kFrontier) {  // a frontier this wide: the depth-first search answers exactly instead
          const ClosestPoint c = closest(p, best_triangle);
          return {c.distance - radius, c.triangle};
        }
        heap[size++] = {far2, b};
        std::push_heap(heap, heap + size, std::greater<Entry>());
      }
      index = near2 < best2 ? a : -1;
    }
    if (index >= 0)
      for (int k = nodes_[index].first; k < nodes_[index].first + nodes_[index].count; ++k) visit(k);
  }
  return {std::sqrt(best2) - radius, best_triangle};
}

bool TriangleBvh::any_within(const Vec3& p, double radius) const {
  if (!(radius > 0)) return false;
  const double r2 = radius * radius;
  int stack[64], top = 0;
  stack[top++] = 0;
  while (top) {
    const Node& node = nodes_[stack[--top]];
    if (box_distance2(p, node.lo, node.hi) >= r2) continue;
    if (node.count) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const Corners& t = triangles_[k];
        if ((closest_on_triangle(p, t.a, t.b, t.c) - p).squaredNorm() < r2) return true;
      }
      continue;
    }
    stack[top++] = node.right;
    stack[top++] = int(&node - nodes_.data()) + 1;
  }
  return false;
}

std::pair<int, double> TriangleBvh::first_hit(const Vec3& origin, const Vec3& unit, double max_t,
                                              double radius) const {
  const Vec3 inverse = unit.cwiseInverse();
  const auto enter = [&](const Node& node, double limit) {
    return box_entry(node.lo, node.hi, radius, origin, inverse, limit);
  };
  int best = -1;
  // A missed box enters at infinity: the ray's length must stay finite for that to exclude it.
  double best_t = std::min(max_t, std::numeric_limits<double>::max());
  // Front to back: the nearer child first, so that the first hits found shorten the ray for the rest.
  std::pair<int, double> stack[64];
  int top = 0;
  if (enter(nodes_[0], best_t) <= best_t) stack[top++] = {0, 0.0};
  while (top) {
    const auto [index, entry] = stack[--top];
    if (entry > best_t) continue;
    const Node& node = nodes_[index];
    if (node.count) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const Corners& tri = triangles_[k];
        if (radius > 0) {
          const double t = sweep_ball(origin, unit, radius, tri.a, tri.b, tri.c, best_t);
          if (t <= best_t) best_t = t, best = order_[k];
          continue;
        }
        const Vec3 e1 = tri.b - tri.a, e2 = tri.c - tri.a, p = unit.cross(e2);
        const double det = e1.dot(p);
        if (det == 0) continue;  // parallel to the triangle's plane
        const double inv = 1 / det;
        const Vec3 s = origin - tri.a;
        const double u = s.dot(p) * inv;
        if (u < -1e-12 || u > 1 + 1e-12) continue;
        const Vec3 q = s.cross(e1);
        const double v = unit.dot(q) * inv;
        if (v < -1e-12 || u + v > 1 + 1e-12) continue;
        const double t = e2.dot(q) * inv;
        if (t > 0 && t <= best_t) best_t = t, best = order_[k];
      }
      continue;
    }
    const double near_t = enter(nodes_[index + 1], best_t), far_t = enter(nodes_[node.right], best_t);
    const bool left_first = near_t <= far_t;
    const std::pair<int, double> first{left_first ? index + 1 : node.right, left_first ? near_t : far_t};
    const std::pair<int, double> second{left_first ? node.right : index + 1, left_first ? far_t : near_t};
    if (second.second <= best_t) stack[top++] = second;
    if (first.second <= best_t) stack[top++] = first;
  }
  return {best, best < 0 ? 0.0 : best_t};
}

std::pair<int, double> TriangleBvh::tree_cast(const std::vector<SphereNode>& tree,
                                              const Eigen::Isometry3d& pose, const Vec3& unit,
                                              double max_t) const {
  int best = -1;
  double best_t = std::min(max_t, std::numeric_limits<double>::max());
  if (tree.empty() || triangles_.empty()) return {best, 0.0};
  // Best first over pairs (ball node, box node), each keyed by when the ball could first reach the box: the
  // pairs near the first touch are opened, the rest are never looked at.
  struct Pair {
    double t;
    int ball, box;
    bool operator<(const Pair& other) const { return t > other.t; }  // the earliest on top
  };
  std::vector<Pair> heap;
  const Vec3 inverse = unit.cwiseInverse();
  const auto centre = [&](int ball) { return Vec3(pose * tree[ball].sphere.center); };
  const auto push = [&](int ball, int box) {
    const double t =
        box_entry(nodes_[box].lo, nodes_[box].hi, tree[ball].sphere.radius, centre(ball), inverse, best_t);
    if (!(t <= best_t)) return;
    heap.push_back({t, ball, box});
    std::push_heap(heap.begin(), heap.end());
  };
  push(0, 0);
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end());
    const Pair p = heap.back();
    heap.pop_back();
    if (p.t > best_t) break;
    const SphereNode& ball = tree[p.ball];
    const Node& box = nodes_[p.box];
    if (ball.leaf() && box.count) {
      const Vec3 c = centre(p.ball);
      for (int k = box.first; k < box.first + box.count; ++k) {
        const Corners& tri = triangles_[k];
        const double t = sweep_ball(c, unit, ball.sphere.radius, tri.a, tri.b, tri.c, best_t);
        if (t <= best_t) best_t = t, best = p.ball;
      }
      continue;
    }
    // Open the larger of the two (a leaf box: the ball; a leaf ball: the box).
    if (box.count || (!ball.leaf() && ball.sphere.radius > 0.5 * (box.hi - box.lo).norm())) {
      push(ball.children[0], p.box);
      push(ball.children[1], p.box);
    } else {
      push(p.ball, p.box + 1);
      push(p.ball, box.right);
    }
  }
  return {best, best < 0 ? 0.0 : best_t};
}

}  // namespace graspkit::geometry::detail
