#include "convex_hull_6d.h"

#include "../common/error.h"
#include "detail/hyperplane_6d.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>

namespace graspkit::geometry {
namespace {

using detail::FilteredHyperplane;

struct Facet {
  std::array<int, 6> v;
  std::array<int, 6> neighbor;  // across the ridge opposite v[i]
  FilteredHyperplane plane;
  int sign = 1;      // outside is where sign · det[v1−v0, …, p−v0] > 0
  int outside = -1;  // first point of its outside set, a list threaded through ConvexHull6::Impl::next
  int furthest = -1;
  double furthest_distance = 0;
  bool alive = true;
};

// Distance from the origin to the simplex of the given points (Wolfe's minimum-norm-point algorithm): robust
// however thin the simplex, where the distance to its hyperplane is not.
double distance_to_simplex(const std::array<const Point6*, 6>& p) {
  std::vector<int> corral;
  std::vector<double> weight;
  int start = 0;
  for (int i = 1; i < 6; ++i)
    if (p[i]->squaredNorm() < p[start]->squaredNorm()) start = i;
  corral.push_back(start);
  weight.push_back(1.0);
  Point6 x = *p[start];
  double scale = 0;
  for (const Point6* q : p) scale = std::max(scale, q->squaredNorm());
  for (int major = 0; major < 64; ++major) {
    int best = 0;
    for (int i = 1; i < 6; ++i)
      if (x.dot(*p[i]) < x.dot(*p[best])) best = i;
    if (x.squaredNorm() - x.dot(*p[best]) <= 1e-15 * scale) break;
    if (std::find(corral.begin(), corral.end(), best) != corral.end()) break;
    corral.push_back(best);
    weight.push_back(0.0);
    for (int minor = 0; minor < 64; ++minor) {
      // The point of least norm in the affine hull of the corral: p0 + Q β.
      const int k = int(corral.size()) - 1;
      Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> q(6, k);  // fixed capacity: no allocation
      for (int i = 0; i < k; ++i) q.col(i) = *p[corral[i + 1]] - *p[corral[0]];
      const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> beta =
          q.colPivHouseholderQr().solve(-*p[corral[0]]);
      std::vector<double> alpha(corral.size());
      alpha[0] = 1.0 - beta.sum();
      for (int i = 0; i < k; ++i) alpha[i + 1] = beta[i];
      if (std::all_of(alpha.begin(), alpha.end(), [](double a) { return a > 1e-14; })) {
        weight = alpha;
        break;
      }
      double theta = 1.0;
      int drop = 0;
      for (std::size_t i = 0; i < alpha.size(); ++i) {
        if (alpha[i] > 1e-14) continue;
        const double t = weight[i] / (weight[i] - alpha[i]);
        if (t < theta) {
          theta = t;
          drop = int(i);
        }
      }
      for (std::size_t i = 0; i < alpha.size(); ++i) weight[i] = theta * alpha[i] + (1 - theta) * weight[i];
      corral.erase(corral.begin() + drop);
      weight.erase(weight.begin() + drop);
    }
    x.setZero();
    for (std::size_t i = 0; i < corral.size(); ++i) x += weight[i] * *p[corral[i]];
  }
  return x.norm();
}

}  // namespace

struct ConvexHull6::Impl {
  std::vector<Point6> points;
  std::vector<Facet> facets;
  std::vector<int> alive;  // indices of the hull's facets after compute()
  Point6 interior = Point6::Zero();
  HullStatus status = HullStatus::flat;
  bool exact =
      false;  // predicates: filtered only, or exact (the fallback when the first run is inconsistent)
  bool consistent = true;  // the horizon ridges of every step paired up
  // Work arrays kept between calls.
  std::vector<int> next;   // outside-set lists: the point after each point, -1 at the end
  std::vector<int> owner;  // the facet whose outside set holds each point, -1 for none
  std::vector<int> visible, visit, pool, created;
  int epoch = 0;
  struct Horizon {
    int facet, slot, outside;
  };
  std::vector<Horizon> horizon;
  // Open-addressing table of the ridges through the apex, keyed by their four other vertices, to pair new
  // facets. A slot is in use when its stamp is the current step's, so the table is never cleared.
  struct Ridge {
    std::uint64_t key;
    int facet, slot, stamp;
  };
  std::vector<Ridge> ridge_table;
  int ridge_stamp = 0;

  std::array<const Point6*, 6> corners(const Facet& f) const {
    std::array<const Point6*, 6> c;
    for (int i = 0; i < 6; ++i) c[i] = &points[f.v[i]];
    return c;
  }
  int side(const Facet& f, const Point6& p) const {
    const int s = detail::filtered_orientation(f.plane, points[f.v[0]], p);
    return f.sign * (s != 0 || !exact ? s : detail::orientation(corners(f), f.plane, p, true));
  }
  double approximate_height(const Facet& f, const Point6& p) const {
    return f.sign * f.plane.normal.dot(p - points[f.v[0]]);
  }
  // The origin's distance below the facet's hyperplane, when the rounding of the normal leaves it accurate to
  // 1e-13 (see hyperplane_6d.cpp); false for a sliver.
  bool accurate_distance(const Facet& f, double& distance) const {
    const Point6 normal = f.sign * f.plane.normal;
    const Point6& v0 = points[f.v[0]];
    const double norm = normal.norm();
    distance = normal.dot(v0) / norm;
    const double error = 40 * std::numeric_limits<double>::epsilon() * f.plane.magnitude / norm *
                         (v0.norm() / std::max(distance, 1e-300) + 1);
    return error <= 1e-13;
  }
  // For any unit u, every point x of the simplex has |x| >= u·x >= min over its vertices of u·v: with the
  // facet's own (if inaccurate) normal, a lower bound of a sliver's distance to the origin.
  double sliver_bound(const Facet& f) const {
    const Point6 u = (f.sign * f.plane.normal).normalized();
    double bound = std::numeric_limits<double>::infinity();
    for (int v : f.v) bound = std::min(bound, u.dot(points[v]));
    return bound;
  }
  double give_up_at = -std::numeric_limits<double>::infinity();  // compute_around_origin's threshold
  bool gave_up = false;  // stopped once the depth was certainly at most give_up_at
  bool complete = true;  // false when compute_around_origin stopped early; then its answer:
  struct Decided {
    bool inside = false;  // the origin strictly inside
    double depth = 0;     // the nearest facet's distance, as origin_depth takes it
    int facet = -1;       // the nearest facet
  } decided;
  // A facet on the given vertices with the given orientation (0: the interior point below it).
  int add_facet(const std::array<int, 6>& v, int sign = 0) {
    Facet f;
    f.v = v;
    f.plane = detail::facet_hyperplane(corners(f));
    // Never 0: the interior is strictly inside.
    f.sign = sign ? sign : -detail::orientation(corners(f), f.plane, interior, exact);
    facets.push_back(f);
    return int(facets.size()) - 1;
  }
  void assign(int point, const std::vector<int>& candidates) {
    owner[point] = -1;  // inside, unless some candidate sees it
    for (int c : candidates) {
      Facet& f = facets[c];
      if (side(f, points[point]) <= 0) continue;
      next[point] = f.outside;
      f.outside = point;
      owner[point] = c;
      const double h = approximate_height(f, points[point]);
      if (f.furthest < 0 || h > f.furthest_distance) {
        f.furthest = point;
        f.furthest_distance = h;
      }
      return;
    }
  }

  bool initial_simplex(std::array<int, 7>& simplex);
  void find_horizon(int start, int apex);
  // Adds `apex`, which lies above facet `start`: the facets it sees go, a cone from it over their horizon
  // comes. The outside sets of the facets that go pass to the new ones (none are kept when steered).
  void add_point(int start, int apex);
  void expand_all();
  bool expand_towards_origin();
  int point_above(const Facet& f) const;
  HullStatus run(bool around_origin);
  HullStatus compute(const std::vector<Point6>& input, bool exact_predicates, bool around_origin);
};

// Seven points far from each other's affine hulls (Gram–Schmidt, greedy). None when the points are flat.
bool ConvexHull6::Impl::initial_simplex(std::array<int, 7>& simplex) {
  const int n = int(points.size());
  Point6 mean = Point6::Zero();
  for (const Point6& p : points) mean += p;
  mean /= n;
  int first = 0;
  for (int i = 1; i < n; ++i)
    if ((points[i] - mean).squaredNorm() > (points[first] - mean).squaredNorm()) first = i;
  simplex[0] = first;
  double extent = 0;
  for (const Point6& p : points) extent = std::max(extent, (p - points[first]).norm());
  if (extent == 0) return false;
  std::vector<Point6> basis;
  for (int k = 1; k < 7; ++k) {
    int best = -1;
    double best_norm = 0;
    Point6 best_residual;
    for (int i = 0; i < n; ++i) {
      Point6 r = points[i] - points[first];
      for (int pass = 0; pass < 2; ++pass)
        for (const Point6& b : basis) r -= r.dot(b) * b;
      if (r.norm() > best_norm) {
        best_norm = r.norm();
        best = i;
        best_residual = r;
      }
    }
    if (best < 0 || best_norm <= 1e-12 * extent) return false;
    simplex[k] = best;
    basis.push_back(best_residual / best_norm);
  }
  return true;
}

// The facets that see the apex (`visible`), found by walking from `start`, which does, and the ridges between
// them and those that do not (`horizon`).
void ConvexHull6::Impl::find_horizon(int start, int apex) {
  // visit[f] is 2·epoch when f sees the apex, 2·epoch + 1 when it does not, anything smaller when not yet
  // asked.
  ++epoch;
  visit.resize(facets.size(), 0);
  visible.assign(1, start);
  visit[start] = 2 * epoch;
  horizon.clear();
  for (std::size_t i = 0; i < visible.size(); ++i) {
    const int f = visible[i];
    for (int j = 0; j < 6; ++j) {
      const int g = facets[f].neighbor[j];
      if (visit[g] < 2 * epoch) {
        visit[g] = side(facets[g], points[apex]) > 0 ? 2 * epoch : 2 * epoch + 1;
        if (visit[g] == 2 * epoch) visible.push_back(g);
      }
      if (visit[g] == 2 * epoch + 1) horizon.push_back({f, j, g});
    }
  }
}

void ConvexHull6::Impl::add_point(int start, int apex) {
  owner[apex] = -1;
  find_horizon(start, apex);
  pool.clear();
  for (int f : visible) {
    for (int q = facets[f].outside; q >= 0; q = next[q])
      if (q != apex) pool.push_back(q);
    facets[f].outside = -1;
    facets[f].alive = false;
  }
  // A cone of new facets from the apex over the horizon ridges.
  std::size_t capacity = std::max<std::size_t>(ridge_table.size(), 16);
  while (capacity < 10 * horizon.size()) capacity <<= 1;
  const int shift = 64 - __builtin_ctzll(capacity);  // Fibonacci hashing: the product's best-mixed top bits
  if (capacity != ridge_table.size()) ridge_table.assign(capacity, Ridge{0, -1, -1, -1});
  ++ridge_stamp;
  int unpaired = 0;
  created.clear();
  for (const Horizon& h : horizon) {
    const Facet& seen = facets[h.facet];
    std::array<int, 6> v;
    v[0] = apex;
    for (int i = 0, k = 1; i < 6; ++i)
      if (i != h.slot) v[k++] = seen.v[i];
    // Oriented without a predicate. The removed vertex w = seen.v[slot] lies below the new facet, and
    // det(apex, ridge…, w) is det(seen.v…, apex), whose sign is seen.sign (the apex is certainly above seen),
    // times the parity of the reordering: apex to the front (6 swaps), w to the back (5 − slot), the ridge
    // sorted (its inversions).
    int parity = (5 - h.slot) % 2;
    for (int i = 1; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j) parity ^= v[i] > v[j];
    std::sort(v.begin() + 1, v.end());  // so that every ridge's other four vertices come out sorted
    const int n = add_facet(v, parity ? seen.sign : -seen.sign);
    created.push_back(n);
    Facet& nf = facets[n];
    nf.neighbor[0] = h.outside;
    Facet& out = facets[h.outside];
    for (int j = 0; j < 6; ++j)
      if (out.neighbor[j] == h.facet) out.neighbor[j] = n;
    for (int i = 1; i < 6; ++i) {  // the ridge opposite v[i] holds the apex and four horizon vertices
      std::uint64_t key = 0;
      for (int j = 1; j < 6; ++j)
        if (j != i) key = key << 16 | std::uint64_t(nf.v[j]);
      std::size_t slot = std::size_t((key * 0x9E3779B97F4A7C15ull) >> shift);
      while (ridge_table[slot].stamp == ridge_stamp && ridge_table[slot].key != key)
        slot = (slot + 1) & (capacity - 1);
      Ridge& r = ridge_table[slot];
      if (r.stamp != ridge_stamp) {
        r = {key, n, i, ridge_stamp};
        ++unpaired;
      } else if (r.slot >= 0) {  // its twin: pair them
        nf.neighbor[i] = r.facet;
        facets[r.facet].neighbor[r.slot] = n;
        r.slot = -1;
        --unpaired;
      } else {
        // Each ridge through the apex is shared by exactly two new facets; with rounding-level decisions a
        // horizon can come out pinched, and then only the exact predicates will do.
        consistent = false;
        return;
      }
    }
  }
  if (unpaired != 0) {
    consistent = false;
    return;
  }
  for (int q : pool) assign(q, created);
}

void ConvexHull6::Impl::expand_all() {
  for (std::size_t f = 0; f < facets.size() && consistent; ++f)
    if (facets[f].alive && facets[f].outside >= 0) add_point(int(f), facets[f].furthest);
}

// The point highest above f of those strictly above it (so f is not yet a facet of the hull), or -1: the
// support point along f's normal, what the steered hull adds next.
int ConvexHull6::Impl::point_above(const Facet& f) const {
  int best = -1;
  double highest = 0;
  for (int q = 0; q < int(points.size()); ++q) {
    if (side(f, points[q]) <= 0) continue;
    const double h = approximate_height(f, points[q]);
    if (best < 0 || h > highest) best = q, highest = h;
  }
  return best;
}

// Quickhull steered to the origin (the idea of Zheng's 2013 quality algorithm, and of EPA's): the facet
// nearest the origin is refined first, by the point highest above it, and the hull is left unfinished once
// that facet is certain to be one of the hull's, no point lying above it. Whatever is built later lies
// outside the current polytope, so the origin's depth can only grow: the nearest facet's distance is the
// depth already, and the origin inside or outside is decided. Points are not kept in outside sets (each
// facet asks all of them, a few dozen dot products), so a step costs only its new facets. False when it
// could not decide (the exact predicate puts the origin on or above a facet that the rounded distances put
// farther): then the whole hull is needed.
bool ConvexHull6::Impl::expand_towards_origin() {
  struct Entry {
    double key;
    int facet;
    bool settled;  // key is the facet's distance as origin_depth measures it, not a lower bound
    bool operator>(const Entry& o) const { return key > o.key; }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  const Point6 origin = Point6::Zero();
  int origin_above = 0;  // live facets with the origin on or above them, by the exact predicate
  std::vector<int> above(facets.size(), 0);
  const auto enqueue = [&](int f) {
    if (int(above.size()) <= f) above.resize(facets.size(), 0);
    above[f] = side(facets[f], origin) >= 0;
    origin_above += above[f];
    double distance = 0;
    if (above[f])
      queue.push({-1.0, f, true});  // first: such a facet decides or must go
    else if (accurate_distance(facets[f], distance))
      queue.push({distance, f, true});
    else
      queue.push({sliver_bound(facets[f]), f, false});
  };
  for (std::size_t f = 0; f < facets.size(); ++f)
    if (facets[f].alive) enqueue(int(f));
  while (!queue.empty() && consistent) {
    Entry e = queue.top();
    queue.pop();
    Facet& f = facets[e.facet];
    if (!f.alive) continue;
    const int q = point_above(f);
    if (q < 0 &&
        !e.settled) {  // a final sliver: its distance to the simplex, exactly as origin_depth takes it
      queue.push({distance_to_simplex(corners(f)), e.facet, true});
      continue;
    }
    if (q >= 0 && give_up_at > -std::numeric_limits<double>::infinity()) {
      // ε <= max over the points of u·p for every unit u: along this facet's normal it may already be low
      // enough.
      const Point6 u = (f.sign * f.plane.normal).normalized();
      if (u.dot(points[q]) <= give_up_at - 1e-12 * std::abs(give_up_at)) {
        gave_up = true;
        complete = false;
        return true;
      }
    }
    if (q < 0) {
      // A facet of the hull, and the nearest: decided, unless the exact predicate sees the origin on or above
      // some other live facet that the rounded distances put farther.
      if (!above[e.facet] && origin_above != 0) return false;
      complete = false;
      decided = {!above[e.facet], e.key, e.facet};
      return true;
    }
    const std::size_t before = facets.size();  // facets only grow: the new ones are [before, size)
    add_point(e.facet, q);
    if (!consistent) return true;
    for (int g : visible)  // the facets the step removed, e.facet among them
      if (above[g]) above[g] = 0, --origin_above;
    for (std::size_t g = before; g < facets.size(); ++g) enqueue(int(g));
  }
  return true;
}

HullStatus ConvexHull6::Impl::compute(const std::vector<Point6>& input, bool exact_predicates,
                                      bool around_origin) {
  // Exact duplicates carry nothing: keep one of each.
  points = input;
  std::sort(points.begin(), points.end(), [](const Point6& a, const Point6& b) {
    return std::lexicographical_compare(a.data(), a.data() + 6, b.data(), b.data() + 6);
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() > 65535)
    throw Error("a 6D hull of more than 65535 distinct points");  // ridge keys: 16 bits a vertex
  exact = exact_predicates;
  if (run(around_origin) == HullStatus::full && !consistent) {
    exact = true;
    run(around_origin);
  }
  return status;
}

HullStatus ConvexHull6::Impl::run(bool around_origin) {
  consistent = true;
  complete = true;
  gave_up = false;
  facets.clear();
  facets.reserve(64 * points.size());
  alive.clear();
  visit.clear();
  epoch = 0;
  ridge_table.clear();
  ridge_stamp = 0;
  status = HullStatus::flat;
  std::array<int, 7> simplex;
  if (points.size() < 7 || !initial_simplex(simplex)) return status;
  interior.setZero();
  for (int i : simplex) interior += points[i];
  interior /= 7;
  {  // The seven points must be affinely independent exactly, not only by the tolerance above.
    Facet probe;
    for (int i = 0; i < 6; ++i) probe.v[i] = simplex[i];
    probe.plane = detail::facet_hyperplane(corners(probe));
    if (detail::orientation(corners(probe), probe.plane, points[simplex[6]], true) == 0) return status;
  }
  for (int i = 0; i < 7; ++i) {  // facet i leaves out simplex vertex i
    std::array<int, 6> v;
    for (int j = 0, k = 0; j < 7; ++j)
      if (j != i) v[k++] = simplex[j];
    add_facet(v);
  }
  for (int i = 0; i < 7; ++i)
    for (int j = 0, k = 0; j < 7; ++j)
      if (j != i) facets[i].neighbor[k++] = j;
  next.assign(points.size(), -1);
  owner.assign(points.size(), -1);
  if (around_origin) {
    if (!expand_towards_origin() && consistent) return run(false);  // undecided: the whole hull
  } else {
    std::vector<int> first_seven(7);
    std::iota(first_seven.begin(), first_seven.end(), 0);
    for (int q = 0; q < int(points.size()); ++q)
      if (std::find(simplex.begin(), simplex.end(), q) == simplex.end()) assign(q, first_seven);
    expand_all();
  }
  for (std::size_t f = 0; f < facets.size(); ++f)
    if (facets[f].alive) alive.push_back(int(f));
  status = HullStatus::full;
  return status;
}

ConvexHull6::ConvexHull6() : impl_(std::make_unique<Impl>()) {}
ConvexHull6::~ConvexHull6() = default;
ConvexHull6::ConvexHull6(ConvexHull6&&) noexcept = default;
ConvexHull6& ConvexHull6::operator=(ConvexHull6&&) noexcept = default;

HullStatus ConvexHull6::compute(const std::vector<Point6>& points, bool exact_predicates) {
  return impl_->compute(points, exact_predicates, false);
}

HullStatus ConvexHull6::compute_around_origin(const std::vector<Point6>& points, double give_up_at) {
  impl_->give_up_at = give_up_at;
  const HullStatus status = impl_->compute(points, false, true);
  impl_->give_up_at = -std::numeric_limits<double>::infinity();
  return status;
}

bool ConvexHull6::gave_up() const { return impl_->gave_up; }

bool ConvexHull6::complete() const { return impl_->complete; }

std::size_t ConvexHull6::facet_count() const { return impl_->alive.size(); }

bool ConvexHull6::contains_origin_strictly() const {
  if (impl_->status != HullStatus::full) return false;
  if (!impl_->complete) return impl_->decided.inside;
  const Point6 origin = Point6::Zero();
  for (int f : impl_->alive)
    if (impl_->side(impl_->facets[f], origin) >= 0) return false;
  return true;
}

Point6 ConvexHull6::nearest_facet_direction() const {
  if (!impl_->complete) {
    const Facet& f = impl_->facets[impl_->decided.facet];
    return (f.sign * f.plane.normal).normalized();
  }
  Point6 best = Point6::Zero();
  double depth = std::numeric_limits<double>::infinity();
  for (int index : impl_->alive) {
    const Facet& f = impl_->facets[index];
    const Point6 u = (f.sign * f.plane.normal).normalized();
    const double distance = u.dot(impl_->points[f.v[0]]);
    if (distance < depth) depth = distance, best = u;
  }
  return best;
}

double ConvexHull6::origin_depth() const {
  if (!contains_origin_strictly()) return 0.0;
  if (!impl_->complete) return impl_->decided.depth;  // the steered hull stopped at the nearest facet
  double depth = std::numeric_limits<double>::infinity();
  std::vector<int> slivers;
  for (int index : impl_->alive) {
    double distance = 0;
    if (impl_->accurate_distance(impl_->facets[index], distance))
      depth = std::min(depth, distance);
    else
      slivers.push_back(index);
  }
  for (int index : slivers) {
    const Facet& f = impl_->facets[index];
    if (impl_->sliver_bound(f) * (1 - 1e-12) >= depth) continue;
    depth = std::min(depth, distance_to_simplex(impl_->corners(f)));
  }
  return depth;
}

double ConvexHull6::volume() const {
  if (!impl_->complete) throw Error("the volume of a hull that compute_around_origin left unfinished");
  double sum = 0;
  for (int index : impl_->alive) {
    const Facet& f = impl_->facets[index];
    sum += std::abs(f.plane.normal.dot(impl_->interior - impl_->points[f.v[0]]));
  }
  return sum / 720.0;  // each facet and the interior point bound a simplex of volume |det| / 6!
}

}  // namespace graspkit::geometry
