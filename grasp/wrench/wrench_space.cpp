#include "wrench_space.h"

#include "../../common/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspkit::grasp {
namespace {

constexpr double kPi = 3.14159265358979323846;

void check(const WrenchSpaceOptions& o) {
  if (!(o.mu >= 0) || !std::isfinite(o.mu)) throw Error("friction coefficient must be finite and >= 0");
  if (o.cone_edges < 3 || o.cone_edges > 64) throw Error("friction cones need 3 to 64 edges");
  if (!(o.torque_scale > 0) || !std::isfinite(o.torque_scale)) throw Error("torque scale must be positive");
  if (!o.center.allFinite()) throw Error("torque reference point must be finite");
}

// Tangents of a unit normal n, chosen as the checks and GraspIt do: t1 = n × (x or y axis), t2 = n × t1.
void tangents(const Vec3& n, Vec3& t1, Vec3& t2) {
  const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  t1 = n.cross(a).normalized();
  t2 = n.cross(t1);
}

}  // namespace

std::string to_string(GraspStatus status) {
  switch (status) {
    case GraspStatus::ok:
      return "ok";
    case GraspStatus::not_force_closure:
      return "not_force_closure";
    case GraspStatus::degenerate:
      return "degenerate";
    default:
      return "no_contacts";
  }
}

std::vector<Wrench> contact_wrenches(const std::vector<Contact>& contacts,
                                     const WrenchSpaceOptions& options) {
  std::vector<Wrench> w;
  contact_wrenches(contacts, options, w);
  return w;
}

std::size_t edge_wrench_count(const std::vector<Contact>& contacts, const WrenchSpaceOptions& options) {
  std::size_t count = 0;
  for (const Contact& c : contacts)
    count += std::size_t(std::max(0, options.cone_edges)) + (c.soft() ? 2 : 0);
  return count;
}

void contact_wrenches(const std::vector<Contact>& contacts, const WrenchSpaceOptions& options,
                      std::vector<Wrench>& w) {
  check(options);
  const std::size_t count = edge_wrench_count(contacts, options);
  if (count > kMaxWrenches)
    throw Error(std::to_string(contacts.size()) + " contacts of " + std::to_string(options.cone_edges) +
                " cone edges make " + std::to_string(count) + " wrenches: a grasp has at most " +
                std::to_string(kMaxWrenches));
  w.clear();
  w.reserve(count);
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Contact& c = contacts[i];
    if (!c.position.allFinite() || !c.normal.allFinite() || c.normal.norm() == 0)
      throw Error("contact " + std::to_string(i) + " has a non-finite position or a zero normal");
    if (!(c.torsion >= 0) || !std::isfinite(c.torsion))
      throw Error("contact " + std::to_string(i) + " has a negative or non-finite torsion coefficient");
    const Vec3 n = -c.normal.normalized();  // the finger pushes inward
    Vec3 t1, t2;
    tangents(n, t1, t2);
    const Vec3 arm = (c.position - options.center) / options.torque_scale;
    for (int j = 0; j < options.cone_edges; ++j) {
      const double theta = 2 * kPi * j / options.cone_edges;
      const Vec3 f = n + options.mu * (std::cos(theta) * t1 + std::sin(theta) * t2);
      Wrench e;
      e << f, arm.cross(f);
      w.push_back(e);
    }
    for (const double sense : {1.0, -1.0}) {
      if (!c.soft()) break;
      Wrench e;
      e << n, arm.cross(n) + sense * c.torsion / options.torque_scale * n;
      w.push_back(e);
    }
  }
}

GraspQuality WrenchSpaceEvaluator::evaluate(const std::vector<Contact>& contacts,
                                            const WrenchSpaceOptions& options, bool volume) {
  return *evaluate(contacts, options, volume, -std::numeric_limits<double>::infinity());
}

std::optional<GraspQuality> WrenchSpaceEvaluator::evaluate_above(const std::vector<Contact>& contacts,
                                                                 const WrenchSpaceOptions& options,
                                                                 double threshold) {
  return evaluate(contacts, options, false, threshold);
}

std::optional<GraspQuality> WrenchSpaceEvaluator::evaluate(const std::vector<Contact>& contacts,
                                                           const WrenchSpaceOptions& options, bool volume,
                                                           double give_up_at) {
  GraspQuality q;
  if (contacts.empty()) return q;
  contact_wrenches(contacts, options, wrenches_);
  if (options.norm == WrenchNorm::linf) {
    // The Minkowski sum of the contacts' force sets, each the hull of its cone edges and zero (a normal force
    // of at most 1 at every contact): every combination of one edge or none per contact.
    sums_.assign(1, Wrench::Zero());
    std::size_t first = 0;  // the contact's first wrench
    for (const Contact& c : contacts) {
      const std::size_t m = std::size_t(options.cone_edges) + (c.soft() ? 2 : 0);
      if (sums_.size() * (m + 1) > 65535)
        throw Error("L-infinity wrench space of more than 65535 sums: use fewer contacts or cone edges");
      const std::size_t n = sums_.size();
      for (std::size_t s = 0; s < n; ++s)
        for (std::size_t j = 0; j < m; ++j) sums_.push_back(sums_[s] + wrenches_[first + j]);
      first += m;
    }
    wrenches_.swap(sums_);
  }
  const geometry::HullStatus hull =
      volume ? hull_.compute(wrenches_) : hull_.compute_around_origin(wrenches_, give_up_at);
  if (hull == geometry::HullStatus::flat) {
    q.status = GraspStatus::degenerate;
    return q;
  }
  if (hull_.gave_up()) return std::nullopt;
  if (volume) q.volume = hull_.volume();
  q.force_closure = hull_.contains_origin_strictly();
  q.status = q.force_closure ? GraspStatus::ok : GraspStatus::not_force_closure;
  if (q.force_closure) q.epsilon = hull_.origin_depth();
  return q;
}

bool WrenchSpaceEvaluator::epsilon_at_most(const std::vector<Contact>& contacts,
                                           const WrenchSpaceOptions& options,
                                           const std::vector<Wrench>& directions, double threshold) {
  if (contacts.empty()) return threshold >= 0;
  contact_wrenches(contacts, options, wrenches_);
  // A direction is given up at the first wrench beyond the threshold: most are, after a few.
  for (const Wrench& u : directions)
    if (std::none_of(wrenches_.begin(), wrenches_.end(),
                     [&](const Wrench& w) { return u.dot(w) > threshold; }))
      return true;
  return false;
}

WrenchSpaceOptions default_wrench_options(const geometry::TriangleMesh& object, const Vec3& center_of_mass) {
  WrenchSpaceOptions o;
  o.center = center_of_mass;
  o.torque_scale = 0;
  for (const Vec3& v : object.vertices)
    o.torque_scale = std::max(o.torque_scale, (v - center_of_mass).norm());
  return o;
}

GraspQuality grasp_quality(const std::vector<Contact>& contacts, const WrenchSpaceOptions& options) {
  WrenchSpaceEvaluator evaluator;
  return evaluator.evaluate(contacts, options);
}

}  // namespace graspkit::grasp
