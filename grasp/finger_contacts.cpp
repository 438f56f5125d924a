#include "finger_contacts.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspkit::grasp {
namespace {

constexpr double kTouch = 1e-6;  // a sphere this close to the surface touches it (then refined by eq. 7)
constexpr int kMaxSteps = 400;

// A sphere moving with a finger link, and how fast it can move per unit of the driven joint: one of the link's
// collision spheres, or (`whole`) the sphere around all of them, which stands for them while it is far.
struct MovingSphere {
  int link = -1;
  Sphere local;  // in the link frame
  double speed = 0;
  double bound = 0;  // lower bound of its clearance at the current configuration
  bool fresh = false;
  bool whole = false;
  int hint = -1;  // the nearest triangle last time
};

// Speed bound of a point fixed in `link` per unit change of the driven joint(s): Σ |rate_j| · lever_j, the lever of
// a revolute joint bounded by the lengths of the chain from it to the point (true in every configuration).
double speed_bound(const HandModel& hand, const std::vector<int>& chain, const std::vector<double>& rates,
                   const Sphere& local) {
  double speed = 0, lever = local.center.norm() + local.radius;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const HandJoint& joint = hand.joints[*it];
    speed += std::abs(rates[*it]) * (joint.type == JointType::revolute ? lever : 1.0);
    lever += joint.origin.translation().norm();
  }
  return speed;
}

struct Refinement {
  const HandModel* hand;
  const std::vector<int>* chain;  // the joints from the palm to the touching link
  const std::vector<double>* rates;
  std::vector<double> base;  // values at x = 0 of the drive
  double x0;
  Pose palm;
  int link;
  Vec3 local, normal, on_plane;
  double radius;
  std::vector<double> values(double x) const {
    std::vector<double> v = base;
    for (std::size_t k = 0; k < v.size(); ++k) v[k] += (x - x0) * (*rates)[k];
    return v;
  }
};

// Eq. 7 / eq. 8 of the paper for the touching sphere: its centre on the touching facet's plane offset by the
// radius, g(x) = n·(c(x) − p) − r = 0, minimised as g² with the analytic derivative.
double refinement_objective(unsigned, const double* x, double* gradient, void* data) {
  const Refinement& r = *static_cast<const Refinement*>(data);
  const std::vector<double> v = r.values(x[0]);
  std::vector<Pose> poses;
  r.hand->chain_poses(r.palm, v, *r.chain, poses);
  const Vec3 c = poses[r.link] * r.local;
  const double g = r.normal.dot(c - r.on_plane) - r.radius;
  if (gradient) {
    Vec3 velocity = Vec3::Zero();
    for (int j : *r.chain) {
      const HandJoint& joint = r.hand->joints[j];
      const Pose frame = poses[joint.parent] * joint.origin;
      const Vec3 axis = frame.linear() * joint.axis;
      velocity += (*r.rates)[j] * (joint.type == JointType::revolute ? Vec3(axis.cross(c - frame.translation())) : axis);
    }
    gradient[0] = 2 * g * r.normal.dot(velocity);
  }
  return g * g;
}

FingerContact contact_of(const CollisionWorld& world, const Vec3& centre, int finger, int link) {
  const geometry::ClosestPoint p = world.object->closest(centre);
  FingerContact fc;
  fc.finger = finger;
  fc.link = link;
  fc.contact.position = p.point;
  const Vec3 away = centre - p.point;
  fc.contact.normal = away.norm() > 0 ? Vec3(away.normalized()) : world.object->normal(p.triangle);
  return fc;
}

// Drives the joints with `rates` from values[drive] to `end` until a sphere of `links` touches the object.
// Returns the touching sphere, or -1: at the limit, when `obstructed` (an obstacle touched first) or `blocked`
// (a sphere is, or starts, deeper than the tolerances). Conservative advancement: each step is the smallest
// clearance-over-speed of all spheres, so nothing passes through a surface; a clearance is queried only when its
// sphere becomes the one that limits the step, and a link's spheres only once its enclosing sphere comes near.
int advance(const HandModel& hand, const Pose& palm, const std::vector<int>& links, int drive, double end,
            const std::vector<double>& rates, std::vector<double>& values, const CollisionWorld& world,
            std::vector<MovingSphere>& spheres, bool& blocked, bool& obstructed) {
  // Each link's chain from the palm, and the joints that place any of them, parents first.
  std::vector<std::vector<int>> chains(hand.links.size());
  std::vector<int> joints;
  for (int l : links) {
    chains[l] = hand.chain_to(l);
    for (int j : chains[l])
      if (std::find(joints.begin(), joints.end(), j) == joints.end()) joints.push_back(j);
  }
  std::sort(joints.begin(), joints.end());
  spheres.clear();
  for (int l : links)
    if (!hand.links[l].spheres.empty())
      spheres.push_back({l, hand.links[l].bound, speed_bound(hand, chains[l], rates, hand.links[l].bound) + 1e-300,
                         -std::numeric_limits<double>::infinity(), false, true});
  blocked = obstructed = false;
  std::vector<Pose> poses;
  hand.chain_poses(palm, values, joints, poses);
  bool at_limit = false;
  const double direction = end >= values[drive] ? 1.0 : -1.0;
  for (int step = 0; step < kMaxSteps; ++step) {
    int best = -1;
    double best_key = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      const double key = at_limit ? spheres[i].bound : spheres[i].bound / spheres[i].speed;
      if (key < best_key) best_key = key, best = int(i);
    }
    if (best < 0) return -1;
    MovingSphere& s = spheres[best];
    if (!s.fresh) {
      const Sphere posed{poses[s.link] * s.local.center, s.local.radius};
      const double object = world.object_gap(posed, s.hint), other = world.obstacle_gap(posed);
      if (!s.whole && (object < -world.object_tolerance || other < -world.obstacle_tolerance)) {
        blocked = true;
        return -1;
      }
      s.bound = std::min(object, other);
      s.fresh = true;
      if (!s.whole && s.bound <= kTouch && other < object) {
        obstructed = true;  // an obstacle stops the finger before the object does
        return -1;
      }
      continue;
    }
    if (s.whole && s.bound < s.local.radius) {
      // Near: the link's own spheres take over from the enclosing one, each starting from the clearance that
      // the enclosing sphere guarantees it.
      const MovingSphere whole = s;
      spheres.erase(spheres.begin() + best);
      for (const Sphere& member : hand.links[whole.link].spheres) {
        const double margin = whole.local.radius - (member.center - whole.local.center).norm() - member.radius;
        spheres.push_back({whole.link, member, speed_bound(hand, chains[whole.link], rates, member) + 1e-300,
                           whole.bound + std::max(0.0, margin), false, false, whole.hint});
      }
      continue;
    }
    if (s.bound <= kTouch) return best;
    if (at_limit) return -1;  // every clearance is positive at the limit: the finger missed
    double delta = best_key;
    const double remaining = std::abs(end - values[drive]);
    if (delta >= remaining) {
      delta = remaining;
      at_limit = true;
    }
    for (std::size_t k = 0; k < values.size(); ++k) values[k] += direction * delta * rates[k];
    if (at_limit) values[drive] = end;
    hand.chain_poses(palm, values, joints, poses);
    for (MovingSphere& m : spheres) m.bound -= m.speed * delta, m.fresh = false;
  }
  return -1;  // did not converge: treated as a miss, never as a contact
}

// Solves eq. 7 on the touching facet for the drive value and keeps it when the sphere then touches exactly.
void refine(const HandModel& hand, const Pose& palm, const std::vector<int>& chain, const std::vector<double>& rates,
            int drive, double end, const MovingSphere& s, std::vector<double>& values, const CollisionWorld& world) {
  const std::vector<Pose> poses = hand.link_poses(palm, values);
  const Vec3 centre = poses[s.link] * s.local.center;
  const geometry::ClosestPoint p = world.object->closest(centre);
  Refinement r{&hand, &chain, &rates, values, values[drive], palm, s.link, s.local.center,
               world.object->normal(p.triangle), p.point, s.local.radius};
  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, 1);
  const double lo = std::min(values[drive], end), hi = std::max(values[drive], end);
  nlopt_set_lower_bounds(opt, &lo);
  nlopt_set_upper_bounds(opt, &hi);
  nlopt_set_min_objective(opt, refinement_objective, &r);
  nlopt_set_xtol_abs1(opt, 1e-14);
  nlopt_set_ftol_abs(opt, 1e-24);
  nlopt_set_maxeval(opt, 40);
  double x = values[drive], f = 0;
  const nlopt_result status = nlopt_optimize(opt, &x, &f);
  nlopt_destroy(opt);
  if (status < 0) return;
  const std::vector<double> candidate = r.values(x);
  const Vec3 c = hand.link_poses(palm, candidate)[s.link] * s.local.center;
  const double gap = world.object->closest(c).distance - s.local.radius;
  if (std::abs(gap) <= 1e-9 && world.obstacle_gap({c, s.local.radius}) >= -world.obstacle_tolerance)
    values = candidate;
}

}  // namespace

ClosingResult close_finger(const HandModel& hand, const Posture& posture, int finger_index, const Pose& palm,
                           std::vector<double>& values, const CollisionWorld& world) {
  const Finger& finger = hand.fingers[finger_index];
  ClosingResult result;
  // Rates of every joint per unit of the driving joint (the mimics are linear).
  std::vector<double> zero = values, one = values;
  zero[finger.joint] = 0;
  one[finger.joint] = 1;
  hand.apply_mimics(posture, zero);
  hand.apply_mimics(posture, one);
  std::vector<double> rates(values.size(), 0.0);
  for (std::size_t k = 0; k < values.size(); ++k) rates[k] = one[k] - zero[k];

  // The drive stops where it, or a joint that follows it, reaches a limit.
  const double direction = finger.closed >= values[finger.joint] ? 1.0 : -1.0;
  double room = std::abs(finger.closed - values[finger.joint]);
  for (std::size_t k = 0; k < values.size(); ++k) {
    const double rate = direction * rates[k];
    if (rate > 0) room = std::min(room, (hand.joints[k].upper - values[k]) / rate);
    if (rate < 0) room = std::min(room, (hand.joints[k].lower - values[k]) / rate);
  }
  const double end = values[finger.joint] + direction * std::max(room, 0.0);

  std::vector<MovingSphere> spheres;
  bool blocked = false, obstructed = false;
  const int touching =
      advance(hand, palm, finger.links, finger.joint, end, rates, values, world, spheres, blocked, obstructed);
  if (blocked || obstructed) {
    result.outcome = blocked ? FingerOutcome::blocked : FingerOutcome::obstructed;
    return result;
  }
  if (touching < 0) return result;  // missed
  const MovingSphere s = spheres[touching];
  refine(hand, palm, hand.chain_to(s.link), rates, finger.joint, end, s, values, world);
  result.outcome = FingerOutcome::touched;
  result.contacts.push_back(contact_of(world, hand.link_poses(palm, values)[s.link] * s.local.center, finger_index, s.link));

  const int tip = finger.links.back();
  if (!finger.breakaway || s.link == tip) return result;
  // Breakaway: the inner link is stopped, the tip joint alone keeps closing.
  const HandJoint& tip_joint = hand.joints[finger.tip_joint];
  std::vector<double> tip_rates(values.size(), 0.0);
  tip_rates[finger.tip_joint] = 1;
  const int tip_touch =
      advance(hand, palm, {tip}, finger.tip_joint, tip_joint.upper, tip_rates, values, world, spheres, blocked, obstructed);
  if (blocked || obstructed || tip_touch < 0) return result;  // the inner link's contact stands alone
  refine(hand, palm, hand.chain_to(tip), tip_rates, finger.tip_joint, tip_joint.upper, spheres[tip_touch], values,
         world);
  result.contacts.push_back(
      contact_of(world, hand.link_poses(palm, values)[tip] * spheres[tip_touch].local.center, finger_index, tip));
  return result;
}

std::optional<Gripper3Placement> place_gripper3(const HandModel& hand, const geometry::SurfaceQueries& object,
                                                const Vec3& origin, const Vec3& approach, const Vec3& closing) {
  const Gripper3Geometry& g = hand.gripper3;
  const Vec3 d = closing.normalized(), a = approach.normalized();
  const auto p1 = object.first_hit(origin, d, std::numeric_limits<double>::infinity());
  if (!p1 || p1->normal.dot(d) <= 0) return std::nullopt;  // the ray must leave the object at P1

  // P2: walk the circle chord by chord, from just outside P1's tangent plane into the object (P1 − s·d), then
  // from there back out towards P1 + s·d: on a convex patch the first chord across the tangent meets the surface.
  const Vec3 e = a.cross(d).normalized();
  const auto circle = [&](double phi) { return Vec3(p1->point + g.separation * (std::cos(phi) * e - std::sin(phi) * d)); };
  constexpr double kChord = M_PI / 12;
  const double tangent = std::atan2(p1->normal.dot(e), p1->normal.dot(d));
  std::vector<std::pair<double, double>> chords;
  for (double phi = tangent - kChord; phi < M_PI / 2; phi += kChord) chords.emplace_back(phi, std::min(phi + kChord, M_PI / 2));
  for (double phi = tangent - kChord; phi > -M_PI / 2; phi -= kChord) chords.emplace_back(std::max(phi - kChord, -M_PI / 2), phi);
  std::optional<Vec3> p2;
  Vec3 n2 = Vec3::Zero();
  for (const auto& [phi0, phi1] : chords) {
    if (p2) break;
    const Vec3 from = circle(phi0), to = circle(phi1);
    const auto hit = object.first_hit(from, to - from, (to - from).norm());
    if (!hit) continue;
    // Exactly on the circle and on the hit facet's plane: A cos φ + B sin φ = C.
    const Vec3& n = hit->normal;
    const double A = g.separation * n.dot(e), B = -g.separation * n.dot(d), C = n.dot(hit->point - p1->point);
    const double R = std::hypot(A, B);
    if (!(R > 0) || std::abs(C) > R) continue;
    const double base = std::atan2(B, A), spread = std::acos(C / R);
    for (double phi : {base - spread, base + spread}) {
      while (phi < phi0 - M_PI) phi += 2 * M_PI;
      while (phi > phi1 + M_PI) phi -= 2 * M_PI;
      if (phi < phi0 - 1e-9 || phi > phi1 + 1e-9) continue;
      const Vec3 q = circle(phi);
      if (object.closest(q).distance <= 1e-9 * (1 + g.separation)) p2 = q, n2 = n;
    }
  }
  if (!p2) return std::nullopt;

  // The hand frame: y along the two fingertips, x across to the single one, z ≈ the approach.
  Vec3 y = (*p2 - p1->point).normalized();
  Vec3 x = (-d - (-d).dot(y) * y).normalized();
  if (x.cross(y).dot(a) < 0) y = -y;
  const Vec3 z = x.cross(y);
  const Vec3 middle = 0.5 * (p1->point + *p2);
  // P3: the far side seen from outside, where the single fingertip closing along −x first touches.
  const double far = g.max_opening + g.tip_radius;
  const auto p3 = object.first_hit(middle + far * x, -x, far);
  if (!p3 || p3->normal.dot(x) <= 0) return std::nullopt;
  const double opening = (p3->point - middle).dot(x);
  if (opening < g.min_opening || opening > g.max_opening) return std::nullopt;
  if (p1->normal.dot(x) >= 0 || n2.dot(x) >= 0) return std::nullopt;
  // The closing motion: nothing between a fingertip's open position and its contact.
  const double travel = 0.5 * (g.max_opening - opening) + g.tip_radius;
  const double lift = 1e-7 * (1 + far);
  if (object.first_hit(p1->point - lift * x, -x, travel) || object.first_hit(*p2 - lift * x, -x, travel) ||
      object.first_hit(p3->point + lift * x, x, travel))
    return std::nullopt;

  Gripper3Placement placement;
  const double half = 0.5 * opening + g.tip_radius;  // tip centre from the hand's centre plane
  placement.palm.linear() << x, y, z;
  placement.palm.translation() = middle - g.tip_radius * x + half * x - g.finger_length * z;
  placement.palm = placement.palm * hand.approach.inverse();
  placement.values = hand.open_configuration(hand.postures.front());
  for (const Finger& f : hand.fingers) placement.values[f.joint] = half;
  hand.apply_mimics(hand.postures.front(), placement.values);
  placement.contacts = {{{p1->point, p1->normal}, 0, -1}, {{*p2, n2}, 0, -1}, {{p3->point, p3->normal}, 1, -1}};
  return placement;
}

}  // namespace graspkit::grasp
