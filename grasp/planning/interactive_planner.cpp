#include "interactive_planner.h"

#include "../../common/error.h"
#include "../../decomposition/inertial_decomposition.h"
#include "../robots/robot_reach.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <tuple>

namespace graspkit::grasp {
namespace {

using Clock = std::chrono::steady_clock;

double milliseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// What the two strategies share: the components cut so far, each robot's plans on them, the clocks.
class Handover {
 public:
  Handover(const RobotModel& first, const RobotModel& second, const geometry::SurfaceQueries& object,
           const Obstacles& environment, const HandoverOptions& options, HandoverResult& result)
      : robots_{&first, &second},
        object_(object),
        environment_(environment),
        options_(options),
        result_(result) {
    for (int r = 0; r < 2; ++r) reach_[r] = std::make_unique<RobotReach>(*robots_[r], options.ik);
    const Clock::time_point start = Clock::now();
    add(decomposition::whole_object(object.mesh()));
    result_.time_cut_ms += milliseconds_since(start);
  }

  // The two parts of component `id` cut normal to its principal axis `axis` (memoised), or {-1, -1} when the
  // plane leaves a side empty or a part too small to hold.
  std::pair<int, int> cut(int id, int axis) {
    const auto key = std::make_pair(id, axis);
    if (const auto it = cuts_.find(key); it != cuts_.end()) return it->second;
    const Clock::time_point start = Clock::now();
    auto [below, above] = decomposition::cut_in_two(parts_[id], axis);
    std::pair<int, int> ids{-1, -1};
    const double least = 1e-3 * parts_.front().mass.volume;
    if (below.mass.volume > least && above.mass.volume > least)
      ids = {add(std::move(below)), add(std::move(above))};
    result_.time_cut_ms += milliseconds_since(start);
    return cuts_[key] = ids;
  }

  // Robot `r`'s best `count` grasps on component `id` amid `obstacles`.
  PlanResult plan(int r, int id, const Obstacles& obstacles, int count) {
    const Clock::time_point start = Clock::now();
    PlannerOptions o = options_.planner;
    o.count = count;
    o.reachability = reach_[r].get();
    const GraspTarget target = GraspTarget::of_component(object_, parts_[id]);
    PlanResult plan = plan_grasps(robots_[r]->hand, target, obstacles, o);
    result_.statistics += plan.statistics;
    result_.time_grasp_ms += milliseconds_since(start);
    return plan;
  }

  // The same amid the environment alone, kept: it does not depend on the other robot.
  const PlanResult& plan_alone(int r, int id, int count) {
    const auto key = std::make_tuple(r, id, count);
    if (const auto it = alone_.find(key); it != alone_.end()) return it->second;
    return alone_[key] = plan(r, id, environment_, count);
  }

  PosedRobot posed(int r, const PlannedGrasp& g) const { return PosedRobot(*robots_[r], *g.arm, g.joints); }

  // The environment and robot `r` holding `g`, its spheres grown by the clearance the other must keep.
  Obstacles around(int r, const PlannedGrasp& g) const {
    Obstacles o = environment_;
    o.add_spheres(posed(r, g).spheres(options_.clearance));
    return o;
  }

  // Robot r's grasps, those whose hand reaches less deep into component `other` first (they leave the other
  // robot room).
  std::vector<const PlannedGrasp*> least_intruding(int r, const std::vector<PlannedGrasp>& grasps,
                                                   int other) const {
    const std::vector<geometry::Plane>& region = parts_[other].region;
    std::vector<std::pair<double, const PlannedGrasp*>> ranked;
    for (const PlannedGrasp& g : grasps) {
      double deepest = -std::numeric_limits<double>::infinity();
      for (const Sphere& s :
           posed_spheres(robots_[r]->hand, robots_[r]->hand.link_poses(g.hand_pose, g.joints))) {
        double depth = std::numeric_limits<double>::infinity();  // inside every half-space by this much
        for (const geometry::Plane& p : region)
          depth = std::min(depth, -p.normal.normalized().dot(s.center - p.point));
        deepest = std::max(deepest, depth + s.radius);
      }
      ranked.emplace_back(deepest, &g);
    }
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<const PlannedGrasp*> out;
    for (const auto& [depth, g] : ranked) out.push_back(g);
    return out;
  }

  // How far the robots' bases are from the components' centres: the pairing that needs less reach first.
  double reach_cost(int first, int second) const {
    return (robots_[0]->base.translation() - parts_[first].mass.center_of_mass).norm() +
           (robots_[1]->base.translation() - parts_[second].mass.center_of_mass).norm();
  }

  void accept(const PlannedGrasp& g0, int c0, const PlannedGrasp& g1, int c1) {
    const Clock::time_point start = Clock::now();
    result_.found = true;
    result_.grasps = {g0, g1};
    result_.component = {c0, c1};
    result_.clearance = clearance(posed(0, g0), posed(1, g1));
    std::vector<Contact> contacts;
    for (const PlannedGrasp* g : {&g0, &g1})
      for (const FingerContact& c : g->contacts) contacts.push_back(c.contact);
    WrenchSpaceEvaluator evaluator;
    result_.both = evaluator.evaluate(contacts, options_.planner.wrench, options_.planner.volumes);
    result_.time_grasp_ms += milliseconds_since(start);
  }

  // The leaves below component `id` after `levels` more cuts, each level normal to the next principal axis.
  std::vector<int> leaves(int id, int levels, int axis) {
    if (levels == 0) return {id};
    const auto [below, above] = cut(id, axis);
    if (below < 0) return {id};
    std::vector<int> out = leaves(below, levels - 1, (axis + 1) % 3);
    const std::vector<int> more = leaves(above, levels - 1, (axis + 1) % 3);
    out.insert(out.end(), more.begin(), more.end());
    return out;
  }

  // Whether the robots holding g0 and g1 keep the clearance.
  bool apart(const PlannedGrasp& g0, const PlannedGrasp& g1) {
    const Clock::time_point start = Clock::now();
    const bool kept = clearance(posed(0, g0), posed(1, g1)) >= options_.clearance;
    result_.time_grasp_ms += milliseconds_since(start);
    return kept;
  }

  const HandoverOptions& options() const { return options_; }

 private:
  int add(decomposition::Component c) {
    result_.components.push_back({c.path, c.region, c.mass.volume, c.mesh.triangles.size()});
    parts_.push_back(std::move(c));
    return int(parts_.size()) - 1;
  }

  const RobotModel* robots_[2];
  std::unique_ptr<RobotReach> reach_[2];
  const geometry::SurfaceQueries& object_;
  const Obstacles& environment_;
  const HandoverOptions& options_;
  HandoverResult& result_;
  std::vector<decomposition::Component> parts_;  // ids as in result.components; 0 is the whole object
  std::map<std::pair<int, int>, std::pair<int, int>> cuts_;
  std::map<std::tuple<int, int, int>, PlanResult> alone_;
};

// One try of Algorithm 3 on a pairing (robot 0 on `first`, robot 1 on `second`): robot 0 plans alone and
// holds its best grasp while robot 1 plans around it; failing that, robot 0's next best grasps (a plan for
// several: those that reach least into the other component first), then the same the other way round
// (UPDATE_ROBOT_CONFIGURATIONS).
bool try_pairing(Handover& h, int first, int second) {
  const HandoverOptions& o = h.options();
  const int component[2] = {first, second};
  for (const int held : {0, 1}) {
    const int moving = 1 - held;
    std::vector<Pose> held_poses;  // the grasps of `held` tried so far
    for (const int count : {1, o.first_grasps}) {
      const PlanResult& alone = h.plan_alone(held, component[held], count);
      if (alone.grasps.empty()) return false;  // a component one robot cannot hold at all
      for (const PlannedGrasp* g : h.least_intruding(held, alone.grasps, component[moving])) {
        if (std::any_of(held_poses.begin(), held_poses.end(),
                        [&](const Pose& p) { return p.isApprox(g->hand_pose, 1e-12); }))
          continue;
        held_poses.push_back(g->hand_pose);
        const PlanResult other = h.plan(moving, component[moving], h.around(held, *g), 1);
        if (other.grasps.empty()) continue;
        if (held == 0)
          h.accept(*g, first, other.grasps.front(), second);
        else
          h.accept(other.grasps.front(), first, *g, second);
        return true;
      }
      if (count >= o.first_grasps) break;
    }
  }
  return false;
}

// Algorithm 3, stepwise: the object cut in two through its centre of mass normal to each inertial axis in
// turn, the two parts paired with the robots (the pairing that needs less reach first); then, a level deeper,
// one part of such a cut cut again by each of its own axes, and the new parts paired with each other and with
// the parts left (of each such set, the pairings that need less reach first), until a pair is found or the
// tries run out.
void stepwise(Handover& h, HandoverResult& result) {
  const HandoverOptions& o = h.options();
  // A way of cutting the object at some level: the parts kept from the level above and the one cut now, by
  // which of its axes. Cuts are made as their ways are tried.
  struct Way {
    std::vector<int> kept;
    int cut, axis;
  };
  std::vector<Way> ways;
  for (int axis = 0; axis < 3; ++axis) ways.push_back({{}, 0, axis});
  std::set<std::pair<int, int>> tried;
  for (int depth = 1; depth <= o.depth; ++depth) {
    std::vector<Way> deeper;
    for (const Way& way : ways) {
      const auto [below, above] = h.cut(way.cut, way.axis);
      if (below < 0) continue;
      std::vector<int> parts = way.kept;
      parts.push_back(below);
      parts.push_back(above);
      std::vector<std::pair<int, int>> pairings;  // each with at least one new part
      for (std::size_t i = 0; i < parts.size(); ++i)
        for (std::size_t j = std::max(i + 1, way.kept.size()); j < parts.size(); ++j)
          for (const auto& pairing : {std::make_pair(parts[i], parts[j]), std::make_pair(parts[j], parts[i])})
            if (tried.insert(pairing).second) pairings.push_back(pairing);
      std::stable_sort(pairings.begin(), pairings.end(), [&](const auto& a, const auto& b) {
        return h.reach_cost(a.first, a.second) < h.reach_cost(b.first, b.second);
      });
      for (const auto& [first, second] : pairings) {
        if (result.tries >= o.max_tries) return;
        ++result.tries;
        if (try_pairing(h, first, second)) return;
      }
      for (int axis = 0; axis < 3;
           ++axis)  // each part cut by its main axis, then by the next: the parts alternate
        for (std::size_t k = 0; k < parts.size(); ++k) {
          std::vector<int> kept = parts;
          kept.erase(kept.begin() + std::ptrdiff_t(k));
          deeper.push_back({kept, parts[k], axis});
        }
    }
    ways = std::move(deeper);
  }
}

// Decompose to the full depth; each robot plans alone on every leaf; the pair of grasps on two different
// leaves with the largest smaller ε whose robots keep the clearance.
void complete(Handover& h, HandoverResult& result) {
  const HandoverOptions& o = h.options();
  const std::vector<int> leaves = h.leaves(0, o.depth, 0);
  if (leaves.size() < 2) return;
  struct Option {
    double score;
    int c0, c1;
    std::size_t g0, g1;
  };
  std::vector<std::pair<int, int>> pairs;
  for (int a : leaves)
    for (int b : leaves)
      if (a != b) pairs.emplace_back(a, b);
  std::stable_sort(pairs.begin(), pairs.end(), [&](const auto& x, const auto& y) {
    return h.reach_cost(x.first, x.second) < h.reach_cost(y.first, y.second);
  });
  if (int(pairs.size()) > o.max_tries) pairs.resize(o.max_tries);
  std::vector<Option> options;
  for (const auto& [a, b] : pairs) {
    ++result.tries;
    const PlanResult& p0 = h.plan_alone(0, a, o.planner.count);
    const PlanResult& p1 = h.plan_alone(1, b, o.planner.count);
    for (std::size_t i = 0; i < p0.grasps.size(); ++i)
      for (std::size_t j = 0; j < p1.grasps.size(); ++j)
        options.push_back({std::min(p0.grasps[i].quality.epsilon, p1.grasps[j].quality.epsilon), a, b, i, j});
  }
  std::stable_sort(options.begin(), options.end(),
                   [](const Option& x, const Option& y) { return x.score > y.score; });
  for (const Option& c : options) {
    const PlannedGrasp& g0 = h.plan_alone(0, c.c0, o.planner.count).grasps[c.g0];
    const PlannedGrasp& g1 = h.plan_alone(1, c.c1, o.planner.count).grasps[c.g1];
    if (!h.apart(g0, g1)) continue;
    h.accept(g0, c.c0, g1, c.c1);
    return;
  }
}

}  // namespace

PlannerOptions handover_planner_defaults() {
  PlannerOptions o;
  o.count = 3;
  o.patience = 10;
  o.give_up = 1000;
  return o;
}

std::string to_string(HandoverStrategy strategy) {
  return strategy == HandoverStrategy::stepwise ? "stepwise" : "complete";
}

HandoverResult plan_handover(const RobotModel& first, const RobotModel& second,
                             const geometry::SurfaceQueries& object, const Obstacles& environment,
                             const HandoverOptions& options) {
  if (options.max_tries < 1 || options.depth < 1 || options.first_grasps < 1 || !(options.clearance >= 0))
    throw Error(
        "plan_handover: max_tries, depth and first_grasps must be positive and the clearance not negative");
  HandoverResult result;
  Handover h(first, second, object, environment, options, result);
  if (options.strategy == HandoverStrategy::stepwise)
    stepwise(h, result);
  else
    complete(h, result);
  return result;
}

}  // namespace graspkit::grasp
