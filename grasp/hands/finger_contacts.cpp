#include "finger_contacts.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <optional>

namespace graspkit::grasp {
namespace {

constexpr double kTouch = 1e-6;  // a sphere this close to the surface touches it (then refined by eq. 7)
constexpr int kMaxSteps = 400;   // motions of conservative advancement before it gives up (a miss)
constexpr double kOvershoot =
    0.25;  // of the object tolerance: how deep a sphere may go before eq. 7 takes over
// A pad (HandModel::pads) touches wherever its proxies come within this of the surface once one touches: the
// give of a rubber pad under a grasp's force, and the proxies' own waviness. A parallel gripper's jaws, flat
// pads meant to lie against a face, get twice that: pads a little off parallel to the face (a Robotiq
// 2F-140's along a plate's brim) touch along their length (with 0.5 mm counted, only at one end each). A
// dexterous hand's rounded fingertips keep the narrow band: with the wide one their grasps held in MuJoCo
// less often (suite: 5 fewer of 88).
constexpr double kPadBand = 5e-4;
constexpr double kJawPadBand = 1e-3;
constexpr std::size_t kPadContacts = 4;
constexpr double kJawTouch = 1e-6;  // a jaw this close to the surface when the other touches touches too  //
                                    // at most, per touching link: the corners of the area, as far as they go

// Joint values driven by dt from `base`, every joint at its rate (the mimics are linear), into `out` (which
// may be `base` itself: element by element).
void drive_joints(const std::vector<double>& base, const std::vector<double>& rates, double dt,
                  std::vector<double>& out) {
  out.resize(base.size());
  for (std::size_t k = 0; k < base.size(); ++k) out[k] = base[k] + dt * rates[k];
}

// A sphere moving with a finger link, and how fast it can move per unit of the driven joint: a node of the
// link's sphere tree, which stands for the spheres below it while it is far.
struct MovingSphere {
  int link = -1;
  int node = 0;
  Sphere local;  // in the link frame
  bool leaf = false;
  double speed = 0;
  double object = 0, obstacle = 0;  // lower bounds of its clearances at the current configuration
  bool fresh = false;
  int hint = -1;  // the nearest triangle last time
  double clearance() const { return std::min(object, obstacle); }
  // How far it may move: into the object by the overshoot allowance, into an obstacle not at all.
  double room(double allowance) const { return std::min(object + allowance, obstacle); }
};

// Speed bound of a point fixed in `link` per unit change of the driven joint(s): Σ |rate_j| · lever_j, the
// lever of a revolute joint bounded by the lengths of the chain from it to the point (true in every
// configuration).
double speed_bound(const HandModel& hand, const std::vector<int>& chain, const std::vector<double>& rates,
                   const Sphere& local) {
  double speed = 0, lever = local.center.norm() + local.radius;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Joint& joint = hand.joints[*it];
    speed += std::abs(rates[*it]) * (joint.type == JointType::revolute ? lever : 1.0);
    lever += joint.origin.translation().norm();
  }
  return speed;
}

// One sphere of a link moving with the drive x: every joint at base + (x − x0)·rate. The poses of its chain
// are kept, so that evaluating costs one pass of forward kinematics and no allocation.
struct Refinement {
  const HandModel* hand;
  const std::vector<int>* chain;  // the joints from the palm to the touching link
  const std::vector<double>* rates;
  std::vector<double> base;  // values at x = x0
  double x0;
  Pose palm;
  int link;
  Vec3 local;
  double radius;
  Vec3 normal = Vec3::Zero(), on_plane = Vec3::Zero();  // eq. 7's plane: the touching facet
  std::vector<double> scratch = {};
  std::vector<Pose> poses = {};
  const std::vector<double>& values(double x) {
    drive_joints(base, *rates, x - x0, scratch);
    return scratch;
  }
  Vec3 centre(double x) {
    hand->chain_poses(palm, values(x), *chain, poses);
    return poses[link] * local;
  }
};

// Eq. 7 / eq. 8 of the paper for the touching sphere: its centre on the touching facet's plane offset by the
// radius, g(x) = n·(c(x) − p) − r = 0, minimised as g² with the analytic derivative.
double refinement_objective(unsigned, const double* x, double* gradient, void* data) {
  Refinement& r = *static_cast<Refinement*>(data);
  const Vec3 c = r.centre(x[0]);
  const double g = r.normal.dot(c - r.on_plane) - r.radius;
  if (gradient) {
    Vec3 velocity = Vec3::Zero();
    for (int j : *r.chain) {
      const Joint& joint = r.hand->joints[j];
      const Pose frame = r.poses[joint.parent] * joint.origin;
      const Vec3 axis = frame.linear() * joint.axis;
      velocity += (*r.rates)[j] *
                  (joint.type == JointType::revolute ? Vec3(axis.cross(c - frame.translation())) : axis);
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

// A one-parameter motion of some links: their poses at t (the other entries of `poses` are left alone) and a
// bound on how fast a point fixed in a link moves per unit of t, valid over the whole motion.
struct Motion {
  std::vector<int> links;
  std::function<void(double t, std::vector<Pose>& poses)> pose;
  std::function<double(int link, const Sphere& local)> speed;
};

struct Advance {
  int touching = -1;  // the sphere that touches the object; -1: none (see the flags)
  bool blocked = false, obstructed = false;
  double t = 0, previous = 0;  // where it stopped, and the value before the last step
};

// Moves `motion` from t0 towards t1 until a sphere of its links touches the object. Stops without a touch at
// t1, when `obstructed` (an obstacle touched first) or `blocked` (a sphere is, or starts, deeper than the
// tolerances). Conservative advancement: each step is the smallest room-over-speed of all spheres, so no
// sphere crosses an obstacle's surface or enters the object deeper than the allowance (which turns the
// geometric tail of plain advancement into a few steps; the caller then finds the exact touch between
// `previous` and t). A clearance is queried only when its sphere becomes the one that limits the step, and a
// node's children only once the node comes near.
Advance advance(const HandModel& hand, const Motion& motion, double t0, double t1,
                const CollisionWorld& world, std::vector<MovingSphere>& spheres) {
  const auto moving = [&](int link, int node, double object, double obstacle, int hint) {
    const SphereNode& n = hand.links[link].tree[node];
    return MovingSphere{link,   node,     n.sphere, n.leaf(), motion.speed(link, n.sphere) + 1e-300,
                        object, obstacle, false,    hint};
  };
  constexpr double kUnknown = -std::numeric_limits<double>::infinity();
  spheres.clear();
  for (int l : motion.links)
    if (!hand.links[l].tree.empty()) spheres.push_back(moving(l, 0, kUnknown, kUnknown, -1));
  const double allowance = kOvershoot * world.object_tolerance;
  std::vector<Pose> poses(hand.links.size(), Pose::Identity());
  Advance out;
  out.t = out.previous = t0;
  motion.pose(t0, poses);
  bool at_limit = false;
  const double direction = t1 >= t0 ? 1.0 : -1.0;
  // Steps count motions only: between two, each sphere is queried at most once and each tree node split once.
  for (int step = 0; step < kMaxSteps;) {
    int best = -1;
    double best_key = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      const double key = at_limit ? spheres[i].clearance() : spheres[i].room(allowance) / spheres[i].speed;
      if (key < best_key) best_key = key, best = int(i);
    }
    if (best < 0) return out;
    MovingSphere& s = spheres[best];
    if (!s.fresh) {
      const Sphere posed{poses[s.link] * s.local.center, s.local.radius};
      s.object = world.object_gap(posed, s.hint);
      // Of the obstacles it needs to know no more than that they leave it more room than the object does.
      s.obstacle = world.obstacle_gap(posed, std::max(s.object + allowance, 2 * kTouch));
      s.fresh = true;
      if (s.leaf && (s.object < -world.object_tolerance || s.obstacle < -world.obstacle_tolerance)) {
        out.blocked = true;
        return out;
      }
      if (s.leaf && s.obstacle <= kTouch && s.obstacle < s.object) {
        out.obstructed = true;  // an obstacle stops the motion before the object does
        return out;
      }
      continue;
    }
    if (!s.leaf && s.clearance() < s.local.radius) {
      // Near: the node's children take over, each starting from the clearances that the node guarantees it.
      const MovingSphere parent = s;
      spheres.erase(spheres.begin() + best);
      for (int child : hand.links[parent.link].tree[parent.node].children) {
        const Sphere& c = hand.links[parent.link].tree[child].sphere;
        const double margin =
            std::max(0.0, parent.local.radius - (c.center - parent.local.center).norm() - c.radius);
        spheres.push_back(
            moving(parent.link, child, parent.object + margin, parent.obstacle + margin, parent.hint));
      }
      continue;
    }
    if (s.object <= kTouch) {
      out.touching = best;
      return out;
    }
    if (at_limit) return out;  // every clearance is positive at the limit: nothing touched
    ++step;
    double delta = best_key;
    const double remaining = std::abs(t1 - out.t);
    if (delta >= remaining) {
      delta = remaining;
      at_limit = true;
    }
    out.previous = out.t;
    out.t = at_limit ? t1 : out.t + direction * delta;
    motion.pose(out.t, poses);
    for (MovingSphere& m : spheres)
      m.object -= m.speed * delta, m.obstacle -= m.speed * delta, m.fresh = false;
  }
  out.touching = -1;  // did not converge: treated as a miss, never as a contact
  return out;
}

// Rates of every joint per unit of the driving joint `drive` (the mimics are linear).
std::vector<double> drive_rates(const HandModel& hand, const Posture& posture, int drive,
                                const std::vector<double>& values) {
  std::vector<double> zero = values, one = values;
  zero[drive] = 0;
  one[drive] = 1;
  hand.apply_mimics(posture, zero);
  hand.apply_mimics(posture, one);
  std::vector<double> rates(values.size(), 0.0);
  for (std::size_t k = 0; k < values.size(); ++k) rates[k] = one[k] - zero[k];
  return rates;
}

// The links' velocities per unit of the drive when every joint that moves them slides (a prismatic jaw): each
// link then translates along a fixed line, the same in every configuration of the motion. Empty when a
// moving joint turns, or a link stands still.
std::optional<std::vector<Vec3>> sliding_velocities(const HandModel& hand, const std::vector<int>& links,
                                                    const std::vector<double>& rates,
                                                    const std::vector<Pose>& poses) {
  std::vector<Vec3> velocity(hand.links.size(), Vec3::Zero());
  for (int l : links)
    for (int j : hand.chain_to(l)) {
      if (rates[j] == 0) continue;
      const Joint& joint = hand.joints[j];
      if (joint.type != JointType::prismatic) return std::nullopt;
      velocity[l] += rates[j] * (poses[joint.parent].linear() * joint.origin.linear() * joint.axis);
    }
  for (int l : links)
    if (!(velocity[l].norm() > 0)) return std::nullopt;  // advance() knows links that stand still
  return velocity;
}

// The first touch of links that translate (`velocity` per unit of t, none zero) from t0 towards t1, exact to
// rounding: each link's sphere tree cast along its line. The same outcomes as advance(); the touching sphere
// is spheres[0].
Advance slide(const HandModel& hand, const std::vector<int>& links, const std::vector<Vec3>& velocity,
              const std::vector<Pose>& poses, double t0, double t1, const CollisionWorld& world,
              std::vector<MovingSphere>& spheres) {
  const double span = std::abs(t1 - t0), direction = t1 >= t0 ? 1.0 : -1.0;
  double object = std::numeric_limits<double>::infinity(), obstacle = object;  // in units of t
  int link = -1, leaf = -1;
  for (int l : links) {
    const double speed = velocity[l].norm();
    const CollisionWorld::TreeSweep sweep = world.sweep_tree(
        hand.links[l].tree, poses[l], direction * velocity[l] / speed, std::min(span, object) * speed);
    if (sweep.object / speed < object) object = sweep.object / speed, link = l, leaf = sweep.leaf;
    obstacle = std::min(obstacle, sweep.obstacle / speed);
  }
  Advance out;
  const double first = std::min(object, obstacle);
  if (first == 0)  // touching from the start: blocked when a sphere is in deeper than the tolerances allow
    for (int l : links)
      if (!world.admits_tree(hand.links[l].tree, poses[l])) {
        out.blocked = true;
        return out;
      }
  out.t = out.previous = t0 + direction * std::min(first, span);
  if (obstacle < object) {
    out.obstructed = true;
  } else if (link >= 0) {
    spheres.assign(1, MovingSphere{link, leaf, hand.links[link].tree[leaf].sphere, true});
    out.touching = 0;
  }
  return out;
}

// The closing of one finger with t the drive value: the drive from `values`, the joints that follow it at
// `rates`.
Motion finger_motion(const HandModel& hand, const Pose& palm, const std::vector<int>& links, int drive,
                     const std::vector<double>& rates, const std::vector<double>& values) {
  auto chains = std::make_shared<std::vector<std::vector<int>>>(hand.links.size());
  auto joints = std::make_shared<std::vector<int>>();  // that place any of the links, parents first
  for (int l : links) {
    (*chains)[l] = hand.chain_to(l);
    for (int j : (*chains)[l])
      if (std::find(joints->begin(), joints->end(), j) == joints->end()) joints->push_back(j);
  }
  std::sort(joints->begin(), joints->end());
  auto scratch = std::make_shared<std::vector<double>>(values);
  Motion m;
  m.links = links;
  m.pose = [&hand, palm, joints, rates, values, t0 = values[drive], scratch](double t,
                                                                             std::vector<Pose>& poses) {
    drive_joints(values, rates, t - t0, *scratch);
    hand.chain_poses(palm, *scratch, *joints, poses);
  };
  m.speed = [&hand, chains, rates](int link, const Sphere& local) {
    return speed_bound(hand, (*chains)[link], rates, local);
  };
  return m;
}

// Solves eq. 7 on the touching facet for the drive value, between `previous` (before the step that reached
// the touch) and the end, and keeps it when the sphere then touches exactly. The motion up to the current
// value is verified; beyond it only when the sphere has not yet reached the surface (it is then within kTouch
// of it). Where the touch is on an edge or a vertex (eq. 7's plane is not the surface there) and the sphere
// has gone in, a root search on the true clearance finds the touch instead.
void refine(const HandModel& hand, const Pose& palm, const std::vector<int>& chain,
            const std::vector<double>& rates, int drive, double previous, double end, const MovingSphere& s,
            std::vector<double>& values, const CollisionWorld& world) {
  const double current = values[drive];
  Refinement r{&hand, &chain, &rates, values, current, palm, s.link, s.local.center, s.local.radius};
  const auto gap_at = [&](double x, Vec3* centre = nullptr) {
    const Vec3 c = r.centre(x);
    if (centre) *centre = c;
    return world.object->closest(c).distance - r.radius;
  };
  const Vec3 centre = r.centre(current);
  const geometry::ClosestPoint p = world.object->closest(centre);
  const double gap = p.distance - r.radius;
  r.normal = world.object->normal(p.triangle);
  r.on_plane = p.point;
  // Eq. 7 holds where the sphere meets the facet's face; nearest to an edge or a corner, its plane is not the
  // surface there and the root search below finds the touch.
  const Vec3 away = centre - p.point;
  if (std::abs(away.dot(r.normal)) >= (1 - 1e-9) * away.norm()) {
    nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, 1);
    const double lo = std::min(previous, end), hi = std::max(previous, end);
    nlopt_set_lower_bounds(opt, &lo);
    nlopt_set_upper_bounds(opt, &hi);
    nlopt_set_min_objective(opt, refinement_objective, &r);
    nlopt_set_stopval(opt, 1e-26);  // |g| <= 1e-13 m: touching to rounding
    nlopt_set_xtol_abs1(opt, 1e-14);
    nlopt_set_ftol_abs(opt, 1e-24);
    nlopt_set_maxeval(opt, 40);
    double x = current, f = 0;
    const nlopt_result status = nlopt_optimize(opt, &x, &f);
    nlopt_destroy(opt);
    const bool verified =
        (x - previous) * (x - current) <= 0 || (gap >= 0 && (x - current) * (end - current) >= 0);
    if (status >= 0 && verified) {
      Vec3 c;
      if (std::abs(gap_at(x, &c)) <= 1e-9 && world.obstacle_gap({c, r.radius}) >= -world.obstacle_tolerance) {
        values = r.values(x);
        return;
      }
    }
  }
  if (gap >= 0) return;
  // Illinois regula falsi on the clearance, bracketed by the value before the last step (outside) and now.
  double outside = previous, inside = current, g_out = gap_at(outside), g_in = gap;
  if (g_out < 0) return;  // already in before the last step: the allowance bounds how deep
  for (int side = 0, k = 0; k < 60 && (side != 1 || g_out > 1e-9) && std::abs(inside - outside) > 1e-15;
       ++k) {
    const double mid = inside - g_in * (inside - outside) / (g_in - g_out);
    const double g = gap_at(mid);
    if (g < 0) {
      inside = mid, g_in = g;
      if (side == -1) g_out *= 0.5;
      side = -1;
    } else {
      outside = mid, g_out = g;
      if (side == 1) g_in *= 0.5;
      side = 1;
    }
  }
  values = r.values(outside);
}

// Calls found(centre, gap) for each leaf of a posed sphere tree whose gap to the object is at most `band`
// (world centre, its gap); found returns the band for the rest (the nearest so far, to find the nearest).
// Nodes go by a lower bound of their gap, leaves by the exact one. Returns the last band.
template <class Found>
double within_gap(const std::vector<SphereNode>& tree, const Pose& pose, const CollisionWorld& world,
                  double band, Found found) {
  std::vector<int> stack;
  if (!tree.empty()) stack.push_back(0);
  int hint = -1;
  while (!stack.empty()) {
    const SphereNode& node = tree[stack.back()];
    stack.pop_back();
    const Vec3 centre = pose * node.sphere.center;
    if (world.object->clearance_bound(centre, node.sphere.radius, 0.25, hint, band) > band) continue;
    if (!node.leaf()) {
      stack.insert(stack.end(), {node.children[0], node.children[1]});
      continue;
    }
    const double gap = world.object->closest(centre, hint).distance - node.sphere.radius;
    if (gap <= band) band = found(centre, gap);
  }
  return band;
}

// The contacts of a link lying against the object: the closest surface points of its proxies within the band
// of it, thinned to the few that span them most (farthest-point order from the first touch). Appended after
// the first touch; the first touch itself becomes a pad contact when any other joins it.
void add_pad_contacts(const HandModel& hand, const Pose& link_pose, int link, int finger,
                      const CollisionWorld& world, std::vector<FingerContact>& contacts) {
  const Link& l = hand.links[link];
  const double band = hand.fingers[std::size_t(finger)].parallel_jaws() ? kJawPadBand : kPadBand;
  std::vector<Vec3> centres;
  within_gap(l.tree, link_pose, world, band, [&](const Vec3& centre, double) {
    centres.push_back(centre);
    return band;
  });
  std::vector<FingerContact> candidates;
  for (const Vec3& c : centres) candidates.push_back(contact_of(world, c, finger, link));
  std::vector<Vec3> chosen{contacts.back().contact.position};
  const double spacing = 0.5 * l.spheres.front().radius;  // closer ones add nothing an ε notices
  std::vector<FingerContact> added;
  while (chosen.size() < kPadContacts) {
    double farthest = spacing;
    int best = -1;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec3& p : chosen) nearest = std::min(nearest, (candidates[i].contact.position - p).norm());
      if (nearest > farthest) farthest = nearest, best = int(i);
    }
    if (best < 0) break;
    chosen.push_back(candidates[best].contact.position);
    added.push_back(candidates[best]);
  }
  if (added.empty()) return;
  contacts.back().pad = true;
  for (FingerContact& c : added) c.pad = true, contacts.push_back(c);
}

// The closing of `links` (all of a finger's, or one jaw's) by the finger's drive until one of them touches;
// `values` comes back at the touch (or the limit). `touching` is the touching link.
ClosingResult close_links(const HandModel& hand, const Posture& posture, int finger_index,
                          const std::vector<int>& links, const Pose& palm, std::vector<double>& values,
                          const CollisionWorld& world, int& touching_link) {
  const Finger& finger = hand.fingers[finger_index];
  ClosingResult result;
  const std::vector<double> rates = drive_rates(hand, posture, finger.joint, values);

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
  // Jaws that slide touch where a cast along their line says, exactly; other fingers advance to the touch
  // and eq. 7 refines it.
  const std::vector<Pose> start = hand.link_poses(palm, values);
  const std::optional<std::vector<Vec3>> sliding = sliding_velocities(hand, links, rates, start);
  const Advance closing = sliding
                              ? slide(hand, links, *sliding, start, values[finger.joint], end, world, spheres)
                              : advance(hand, finger_motion(hand, palm, links, finger.joint, rates, values),
                                        values[finger.joint], end, world, spheres);
  drive_joints(values, rates, closing.t - values[finger.joint], values);
  if (closing.blocked || closing.obstructed) {
    result.outcome = closing.blocked ? FingerOutcome::blocked : FingerOutcome::obstructed;
    return result;
  }
  if (closing.touching < 0) return result;  // missed
  const MovingSphere s = spheres[closing.touching];
  if (!sliding)
    refine(hand, palm, hand.chain_to(s.link), rates, finger.joint, closing.previous, end, s, values, world);
  result.outcome = FingerOutcome::touched;
  const Pose touching = hand.link_poses(palm, values)[s.link];
  result.contacts.push_back(contact_of(world, touching * s.local.center, finger_index, s.link));
  touching_link = s.link;
  return result;
}

// The jaw (branch of `finger`) that `link` belongs to.
int branch_of(const Finger& finger, int link) {
  for (std::size_t b = 0; b < finger.branches.size(); ++b)
    if (std::find(finger.branches[b].begin(), finger.branches[b].end(), link) != finger.branches[b].end())
      return int(b);
  return -1;
}

}  // namespace

ClosingResult close_finger(const HandModel& hand, const Posture& posture, int finger_index, const Pose& palm,
                           std::vector<double>& values, const CollisionWorld& world) {
  const Finger& finger = hand.fingers[finger_index];
  int link = -1;
  ClosingResult result = close_links(hand, posture, finger_index, finger.links, palm, values, world, link);
  if (result.outcome != FingerOutcome::touched) return result;
  const std::vector<Pose> poses = hand.link_poses(palm, values);
  if (hand.pads) add_pad_contacts(hand, poses[link], link, finger_index, world, result.contacts);
  // A parallel gripper's other jaws: they touch too when the hand is centred on the object (centre_jaws).
  const int first = branch_of(finger, link);
  for (std::size_t b = 0; finger.branches.size() > 1 && b < finger.branches.size(); ++b) {
    if (int(b) == first) continue;
    double best = kJawTouch;
    Vec3 centre = Vec3::Zero();
    int touching = -1;
    for (int l : finger.branches[b])
      best = within_gap(hand.links[l].tree, poses[l], world, best, [&](const Vec3& c, double gap) {
        centre = c, touching = l;
        return gap;
      });
    if (touching < 0) continue;
    result.contacts.push_back(contact_of(world, centre, finger_index, touching));
    if (hand.pads) add_pad_contacts(hand, poses[touching], touching, finger_index, world, result.contacts);
  }
  // Breakaway: the inner link is stopped, the tip joint alone keeps closing (with the joints that mimic it,
  // unless it is itself the drive's mimic), moving the links after it.
  std::vector<int> tip_links = hand.moved_links(finger.tip_joint);
  if (!finger.breakaway || std::find(tip_links.begin(), tip_links.end(), link) != tip_links.end())
    return result;
  tip_links.erase(std::remove_if(tip_links.begin(), tip_links.end(),
                                 [&](int l) { return hand.links[l].spheres.empty(); }),
                  tip_links.end());
  std::vector<MovingSphere> spheres;
  std::vector<double> tip_rates(values.size(), 0.0);
  if (hand.joints[finger.tip_joint].mimic < 0)
    tip_rates = drive_rates(hand, posture, finger.tip_joint, values);
  else
    tip_rates[finger.tip_joint] = 1;
  const Advance tip_closing =
      advance(hand, finger_motion(hand, palm, tip_links, finger.tip_joint, tip_rates, values),
              values[finger.tip_joint], finger.tip_closed, world, spheres);
  if (tip_closing.blocked || tip_closing.obstructed || tip_closing.touching < 0)
    return result;  // the inner link's contact stands alone
  drive_joints(values, tip_rates, tip_closing.t - values[finger.tip_joint], values);
  const MovingSphere& touch = spheres[tip_closing.touching];
  refine(hand, palm, hand.chain_to(touch.link), tip_rates, finger.tip_joint, tip_closing.previous,
         finger.tip_closed, touch, values, world);
  const Pose tip_pose = hand.link_poses(palm, values)[touch.link];
  result.contacts.push_back(contact_of(world, tip_pose * touch.local.center, finger_index, touch.link));
  if (hand.pads) add_pad_contacts(hand, tip_pose, touch.link, finger_index, world, result.contacts);
  return result;
}

namespace {

// How far jaw `branch` of a parallel gripper alone closes, in drive units, with the palm moved by δ along u.
std::optional<double> jaw_travel(const HandModel& hand, const Posture& posture, int finger_index, int branch,
                                 const Pose& palm, double delta, const Vec3& u,
                                 const std::vector<double>& values, const CollisionWorld& world) {
  const Finger& finger = hand.fingers[finger_index];
  std::vector<double> v = values;
  int link = -1;
  const Pose moved = Eigen::Translation3d(delta * u) * palm;
  if (close_links(hand, posture, finger_index, finger.branches[branch], moved, v, world, link).outcome !=
      FingerOutcome::touched)
    return std::nullopt;
  return std::abs(v[finger.joint] - values[finger.joint]);
}

enum class Centring { centred, missed, not_on_one_line };

// Jaws that slide along one line: the palm moved by δ along it lengthens one jaw's way to the object by δ and
// shortens the other's, so one closing of each places the centre; of the way the first jaw gains only a cast
// of δ need look for anything new (past it, that jaw's closing from the palm saw all). not_on_one_line also
// when something stands in that way (the root search decides then).
Centring centre_sliding_jaws(const HandModel& hand, const Posture& posture, int finger_index,
                             const Pose& palm, const std::vector<double>& values, const CollisionWorld& world,
                             Pose& centred) {
  const Finger& finger = hand.fingers[finger_index];
  const std::vector<Pose> start = hand.link_poses(palm, values);
  const std::vector<double> rates = drive_rates(hand, posture, finger.joint, values);
  const auto v0 = sliding_velocities(hand, finger.branches[0], rates, start);
  const auto v1 = sliding_velocities(hand, finger.branches[1], rates, start);
  if (!v0 || !v1) return Centring::not_on_one_line;
  const double closing = finger.closed >= values[finger.joint] ? 1.0 : -1.0;
  const Vec3 c0 = closing * (*v0)[finger.branches[0].front()],
             c1 = closing * (*v1)[finger.branches[1].front()];
  const Vec3 u = -c0.normalized();  // from jaw 1 to jaw 0, along which jaw 1 closes
  if (!(u.dot(c1.normalized()) > 1 - 1e-12)) return Centring::not_on_one_line;
  const auto t0 = jaw_travel(hand, posture, finger_index, 0, palm, 0, u, values, world);
  const auto t1 = jaw_travel(hand, posture, finger_index, 1, palm, 0, u, values, world);
  if (!t0 || !t1) return Centring::missed;
  // Jaw 0's way grows by δ, jaw 1's shrinks by δ: t0 + δ/|c0| = t1 − δ/|c1|.
  const double delta = (*t1 - *t0) / (1 / c0.norm() + 1 / c1.norm());
  const int back = delta > 0 ? 0 : 1;
  const Vec3 way = back == 0 ? Vec3(-u) : u;
  for (int l : finger.branches[back]) {
    const CollisionWorld::TreeSweep sweep = world.sweep_tree(
        hand.links[l].tree, Eigen::Translation3d(delta * u) * start[l], way, std::abs(delta));
    if (std::min(sweep.object, sweep.obstacle) < std::abs(delta)) return Centring::not_on_one_line;
  }
  centred = Eigen::Translation3d(delta * u) * palm;
  return Centring::centred;
}

// Jaws that turn: a root search of the shift along the line between the jaws' tips (their proxies' mean) that
// makes both close at the same drive value, to 1e-8 m.
std::optional<Pose> centre_turning_jaws(const HandModel& hand, const Posture& posture, int finger_index,
                                        const Pose& palm, const std::vector<double>& values,
                                        const CollisionWorld& world) {
  const Finger& finger = hand.fingers[finger_index];
  const auto tip = [&](const std::vector<double>& v, int branch) {
    const std::vector<Pose> poses = hand.link_poses(palm, v);
    Vec3 sum = Vec3::Zero();
    int count = 0;
    for (int l : finger.branches[branch])
      for (const Sphere& s : hand.links[l].spheres) sum += poses[l] * s.center, ++count;
    return count ? Vec3(sum / count) : Vec3(poses[finger.branches[branch].front()].translation());
  };
  Vec3 u = tip(values, 0) - tip(values, 1);
  const double opening = u.norm();
  if (!(opening > 0)) return std::nullopt;
  u /= opening;
  std::vector<double> nudged = values;
  const double h = 1e-3 * (finger.closed - finger.open);
  nudged[finger.joint] += h;
  hand.apply_mimics(posture, nudged);
  const double speed = (tip(nudged, 0) - tip(values, 0)).norm() / std::abs(h);  // metres per drive unit
  if (!(speed > 0)) return std::nullopt;
  // g(δ) = travel₀ − travel₁ grows by about 2/speed per metre of δ: secant steps from Newton's first guess.
  const auto g = [&](double delta) -> std::optional<double> {
    const auto a = jaw_travel(hand, posture, finger_index, 0, palm, delta, u, values, world);
    const auto b = jaw_travel(hand, posture, finger_index, 1, palm, delta, u, values, world);
    if (!a || !b) return std::nullopt;
    return *a - *b;
  };
  double d0 = 0;
  std::optional<double> g0 = g(d0);
  if (!g0) return std::nullopt;
  double d1 = -*g0 * speed / 2;
  for (int k = 0; k < 12 && std::abs(*g0) * speed > 1e-10; ++k) {
    if (std::abs(d1) > opening / 2) return std::nullopt;
    const std::optional<double> g1 = g(d1);
    if (!g1) return std::nullopt;
    const double slope = (*g1 - *g0) / (d1 - d0);
    d0 = d1, g0 = g1;
    if (!(std::abs(slope) > 1e-12)) break;
    d1 = d0 - *g0 / slope;
  }
  if (std::abs(*g0) * speed > 1e-8) return std::nullopt;
  return Pose(Eigen::Translation3d(d0 * u) * palm);
}

}  // namespace

std::optional<Pose> centre_jaws(const HandModel& hand, const Posture& posture, int finger_index,
                                const Pose& palm, const std::vector<double>& values,
                                const CollisionWorld& world) {
  if (!hand.fingers[finger_index].parallel_jaws()) return palm;
  Pose centred = palm;
  switch (centre_sliding_jaws(hand, posture, finger_index, palm, values, world, centred)) {
    case Centring::centred:
      return centred;
    case Centring::missed:
      return std::nullopt;
    default:
      return centre_turning_jaws(hand, posture, finger_index, palm, values, world);
  }
}

std::optional<double> approach_until_contact(const HandModel& hand, const std::vector<double>& values,
                                             const Pose& start, const Vec3& direction, double travel,
                                             const CollisionWorld& world) {
  const Vec3 unit = direction.normalized();
  std::vector<Pose> start_poses;
  hand.link_poses(start, values, start_poses);
  // The object by conservative advancement (a translation: every point moves at unit speed)...
  Motion m;
  for (int l = 0; l < int(hand.links.size()); ++l) m.links.push_back(l);
  m.pose = [&start_poses, unit](double t, std::vector<Pose>& poses) {
    for (std::size_t l = 0; l < poses.size(); ++l) poses[l] = Eigen::Translation3d(t * unit) * start_poses[l];
  };
  m.speed = [](int, const Sphere&) { return 1.0; };
  CollisionWorld object_only = world;
  object_only.obstacles = {};
  std::vector<MovingSphere> spheres;
  const Advance a = advance(hand, m, 0.0, travel, object_only, spheres);
  if (a.blocked || a.touching < 0) return std::nullopt;
  // ...then the obstacles by exact sphere casts, which a hand sliding along a table needs (advancement would
  // crawl): the approach stops at whichever comes first.
  double t = a.t;
  for (std::size_t l = 0; l < hand.links.size(); ++l) {
    if (hand.links[l].spheres.empty()) continue;
    // A link whose bounding sphere sweeps clear of every obstacle up to t needs no test sphere by sphere.
    const Sphere& bound = hand.links[l].bound();
    if (world.obstacle_sweep({start_poses[l] * bound.center, bound.radius}, unit, t) >= t) continue;
    for (const Sphere& s : hand.links[l].spheres)
      t = std::min(t, world.obstacle_sweep({start_poses[l] * s.center, s.radius}, unit, t));
  }
  return t;
}

namespace {

// P2 of gripper3: the second fingertip of the pair, on the circle of radius `separation` about P1 in the
// plane square to the approach `a`, on the surface; its facet's normal in `n2`.
std::optional<Vec3> second_tip_contact(const Gripper3Geometry& g, const geometry::SurfaceQueries& object,
                                       const geometry::RayHit& p1, const Vec3& a, const Vec3& d, Vec3& n2) {
  // P2: walk the circle chord by chord, from just outside P1's tangent plane into the object (P1 − s·d), then
  // from there back out towards P1 + s·d: on a convex patch the first chord across the tangent meets the
  // surface.
  const Vec3 e = a.cross(d).normalized();
  const auto circle = [&](double phi) {
    return Vec3(p1.point + g.separation * (std::cos(phi) * e - std::sin(phi) * d));
  };
  constexpr double kChord = M_PI / 12;
  const double tangent = std::atan2(p1.normal.dot(e), p1.normal.dot(d));
  std::vector<std::pair<double, double>> chords;
  for (double phi = tangent - kChord; phi < M_PI / 2; phi += kChord)
    chords.emplace_back(phi, std::min(phi + kChord, M_PI / 2));
  for (double phi = tangent - kChord; phi > -M_PI / 2; phi -= kChord)
    chords.emplace_back(std::max(phi - kChord, -M_PI / 2), phi);
  std::optional<Vec3> p2;
  for (const auto& [phi0, phi1] : chords) {
    if (p2) break;
    const Vec3 from = circle(phi0), to = circle(phi1);
    const auto hit = object.first_hit(from, to - from, (to - from).norm());
    if (!hit) continue;
    // Exactly on the circle and on the hit facet's plane: A cos φ + B sin φ = C.
    const Vec3& n = hit->normal;
    const double A = g.separation * n.dot(e), B = -g.separation * n.dot(d), C = n.dot(hit->point - p1.point);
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
  return p2;
}

}  // namespace

std::optional<Gripper3Placement> place_gripper3(const HandModel& hand, const geometry::SurfaceQueries& object,
                                                const Vec3& origin, const Vec3& approach,
                                                const Vec3& closing) {
  const Gripper3Geometry& g = hand.gripper3;
  const Vec3 d = closing.normalized(), a = approach.normalized();
  // P1: where the line leaves the object for the last time, found from outside: the only exit for a frame
  // inside a solid, the outer wall for one in a cup's hollow.
  const geometry::BoundingBox& box = object.bounds();
  const double far = (box.max - box.min).norm() + (origin - 0.5 * (box.min + box.max)).norm() + 1.0;
  const auto p1 = object.first_hit(origin + far * d, -d, far);
  if (!p1 || p1->normal.dot(d) <= 0) return std::nullopt;

  Vec3 n2 = Vec3::Zero();
  const std::optional<Vec3> p2 = second_tip_contact(hand.gripper3, object, *p1, a, d, n2);
  if (!p2) return std::nullopt;

  // The hand frame: y along the two fingertips, x across to the single one, z ≈ the approach.
  Vec3 y = (*p2 - p1->point).normalized();
  Vec3 x = (-d - (-d).dot(y) * y).normalized();
  if (x.cross(y).dot(a) < 0) y = -y;
  const Vec3 z = x.cross(y);
  const Vec3 middle = 0.5 * (p1->point + *p2);
  if (p1->normal.dot(x) >= 0 || n2.dot(x) >= 0) return std::nullopt;
  // P3, across from the middle of P1P2 where the single fingertip closing along −x touches: where the
  // material under P1 ends (a handle, a wall thick enough), or else the far side within the gripper's reach
  // (a cup's body).
  const double reach = g.max_opening + g.tip_radius, lift = 1e-7 * (1 + reach);
  const auto fits = [&](const std::optional<geometry::RayHit>& hit) {
    if (!hit || hit->normal.dot(x) <= 0) return false;
    const double opening = (hit->point - middle).dot(x);
    if (opening < g.min_opening || opening > g.max_opening) return false;
    // The closing motion: nothing between a fingertip's pre-grasp position and its contact.
    const double travel = std::min(0.5 * (g.max_opening - opening), g.pregrasp_margin) + g.tip_radius;
    return !object.first_hit(p1->point - lift * x, -x, travel) &&
           !object.first_hit(*p2 - lift * x, -x, travel) &&
           !object.first_hit(hit->point + lift * x, x, travel);
  };
  auto p3 = object.first_hit(middle, x, reach);
  if (!fits(p3)) p3 = object.first_hit(middle + reach * x, -x, reach);
  if (!fits(p3)) return std::nullopt;
  const double opening = (p3->point - middle).dot(x);

  Gripper3Placement placement;
  const double half = 0.5 * opening + g.tip_radius;  // tip centre from the hand's centre plane
  placement.palm.linear() << x, y, z;
  placement.palm.translation() = middle - g.tip_radius * x + half * x - g.finger_length * z;
  placement.palm = placement.palm * hand.approach.inverse();
  placement.values = hand.open_configuration(hand.postures.front());
  for (const Finger& f : hand.fingers) placement.values[f.joint] = half;
  hand.apply_mimics(hand.postures.front(), placement.values);
  // The pair's tips on the first finger, the single tip on the second (on the first too for a hand file
  // that declares one finger).
  const int single = std::min(1, int(hand.fingers.size()) - 1);
  placement.contacts = {
      {{p1->point, p1->normal}, 0, -1}, {{*p2, n2}, 0, -1}, {{p3->point, p3->normal}, single, -1}};
  return placement;
}

}  // namespace graspkit::grasp
