#include "grasp_planner.h"

#include "../../common/error.h"
#include "../../common/parallel_for.h"
#include "reachability.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <random>

namespace graspkit::grasp {
namespace {

// Directions of pure force and of pure torque, 48 each on a Fibonacci sphere: a projection of the wrench hull
// onto either subspace still holds the ball of radius ε, so the smallest support over them bounds ε from
// above, and tighter than single directions would.
constexpr std::size_t kFixedDirections = 96;
std::vector<Wrench> subspace_directions() {
  std::vector<Wrench> out;
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (int block = 0; block < 2; ++block)
    for (int i = 0; i < 48; ++i) {
      const double z = 1 - (2 * i + 1) / 48.0, r = std::sqrt(1 - z * z);
      Wrench u = Wrench::Zero();
      u.segment<3>(3 * block) = Vec3(r * std::cos(golden * i), r * std::sin(golden * i), z);
      out.push_back(u);
    }
  return out;
}

// Whether an arm reaches a candidate's palm orientation: the palm of its frame's direction and turn, with its
// posture's approach frame, at the target's centre of mass backed off along the approach to just outside the
// target (its reach that way, and a palm's standoff). One quick probe per direction × turn × approach frame,
// made when a candidate first asks (postures that share an approach frame, the Barrett's spreads, share it).
class OrientationProbes {
 public:
  OrientationProbes(const HandModel& hand, const GraspTarget& target, const CandidateSpace& candidates,
                    const ReachabilityFilter& reach)
      : target_(target), candidates_(candidates), reach_(reach), approach_class_(hand.postures.size(), 0) {
    for (std::size_t p = 0; p < hand.postures.size(); ++p) {
      const Pose& a = hand.postures[p].approach;
      const auto same = std::find_if(approaches_.begin(), approaches_.end(),
                                     [&](const Pose& b) { return b.isApprox(a, 1e-12); });
      approach_class_[p] = int(same - approaches_.begin());
      if (same == approaches_.end()) approaches_.push_back(a);
    }
    known_.assign(std::size_t(candidates.directions()) * candidates.rotations() * approaches_.size(), -1);
  }

  bool reachable(int id) {
    const Candidate c = candidates_[id];
    const auto [direction, turn] = candidates_.direction_and_turn(c.frame);
    const int approach =
        candidates_.postures() == int(approach_class_.size()) ? approach_class_[c.posture] : 0;
    signed char& known =
        known_[(std::size_t(direction) * candidates_.rotations() + turn) * approaches_.size() + approach];
    if (known < 0) {
      const GraspFrame& f = candidates_.frame(candidates_.frame_index(direction, 0, turn));
      const Vec3 local = target_.frame.axes.transpose() * f.approach;
      double back = 0.05;
      for (int k = 0; k < 3; ++k)
        back += std::abs(local[k]) * (local[k] > 0 ? target_.extent(k, 0) : target_.extent(k, 1));
      known =
          reach_.reachable(f.pose(f.origin - back * f.approach) * approaches_[approach].inverse()) ? 1 : 0;
    }
    return known == 1;
  }

 private:
  const GraspTarget& target_;
  const CandidateSpace& candidates_;
  const ReachabilityFilter& reach_;
  std::vector<int> approach_class_;
  std::vector<Pose> approaches_;
  std::vector<signed char> known_;  // -1: not probed yet
};

}  // namespace

PlanStatistics& PlanStatistics::operator+=(const PlanStatistics& o) {
  candidates += o.candidates;
  kinematic_rejects += o.kinematic_rejects;
  collision_rejects += o.collision_rejects;
  off_target += o.off_target;
  unreachable += o.unreachable;
  not_force_closure += o.not_force_closure;
  force_closure += o.force_closure;
  pruned += o.pruned;
  filtered += o.filtered;
  return *this;
}

struct GraspPlanner::State {
  const PlannerOptions& options;
  const CandidateSpace candidates;
  GraspEvaluator evaluator;
  std::optional<ParallelFor> own_pool;
  ParallelFor& parallel;
  std::vector<GraspEvaluator::Workspace> workspaces;

  // The ranking: the best `count` grasps, best first (ties in the order found), and their ε ascending.
  std::vector<PlannedGrasp> best;
  std::vector<double> ranked;
  // The weakest directions of the ranked grasps join the fixed ones (a ring of the last 64).
  std::vector<Wrench> weak_directions = subspace_directions();
  PlanStatistics stats;

  // The visiting order: every candidate in a seeded random order — the ranking fills with good grasps early
  // (so the bound prunes more) and a stopped plan has looked everywhere — except that the neighbours of each
  // grasp that enters the ranking come next (a stack, last pushed first): a local search that climbs from
  // every improvement. Shuffled as it is read (a Fisher–Yates step per candidate drawn): a plan visits tens
  // of its thousands of candidates, and shuffling them all up front cost more than the rest of its
  // bookkeeping.
  std::vector<int> shuffled;
  std::size_t cursor = 0;
  std::mt19937_64 order_random;
  std::vector<bool> visited;
  std::vector<int> next_up;
  std::optional<OrientationProbes> probes;  // with an arm
  std::vector<int> deferred;                // candidates the arm is unlikely to reach: after all others
  std::size_t deferred_cursor = 0;
  std::size_t unchanged = 0;  // candidates since the best grasp last improved
  std::size_t patience;
  std::size_t batch_size;
  std::vector<int> batch, order;
  std::vector<Evaluation> outcomes;

  State(const HandModel& hand, const GraspTarget& target, const Obstacles& obstacles, const PlannerOptions& o)
      : options(o),
        candidates(hand, target, o.seed, o.rotations, o.displacements,
                   o.reachability ? o.reachability->approach_directions(target.center_of_mass)
                                  : std::vector<Vec3>{}),
        evaluator(hand, target, candidates, obstacles, o),
        parallel(o.pool ? *o.pool : own_pool.emplace(o.threads)),
        workspaces(parallel.threads()),
        shuffled(candidates.size()),
        order_random(o.seed ^ 0x9E3779B97F4A7C15ull),
        visited(candidates.size(), false),
        patience(o.patience ? *o.patience : hand.patience),
        // A batch (8: about one grasp's neighbourhood) is never larger than the patience left. An exhaustive
        // plan (gripper3's, microseconds a candidate) takes batches of 64: its answer does not depend on the
        // order, and waking the threads for every 8 would cost what they save.
        batch_size(patience ? 8 : 64) {
    std::iota(shuffled.begin(), shuffled.end(), 0);
    if (!o.reachability) return;
    // With an arm: its easiest approaches first (a stack: the first of them on top); of the rest those whose
    // orientation it reaches before those it does not.
    const std::vector<int> leading = candidates.leading(o.seed);
    next_up.assign(leading.rbegin(), leading.rend());
    probes.emplace(hand, target, candidates, *o.reachability);
  }

  int next_candidate() {
    while (!next_up.empty()) {
      const int id = next_up.back();
      next_up.pop_back();
      if (!visited[id]) return id;
    }
    while (cursor < shuffled.size()) {
      const std::size_t pick =
          std::uniform_int_distribution<std::size_t>(cursor, shuffled.size() - 1)(order_random);
      std::swap(shuffled[cursor], shuffled[pick]);
      const int id = shuffled[cursor++];
      if (visited[id]) continue;
      if (probes && !probes->reachable(id)) {
        deferred.push_back(id);
        continue;
      }
      return id;
    }
    while (deferred_cursor < deferred.size()) {
      const int id = deferred[deferred_cursor++];
      if (!visited[id]) return id;
    }
    return -1;
  }

  // In order, as if one at a time: the ranking, the weakest directions, the local search, the patience.
  void take(int id, Evaluation& o) {
    evaluator.remember(id, o);
    ++stats.candidates;
    ++unchanged;
    std::size_t* const rejects[] = {&stats.kinematic_rejects,
                                    &stats.collision_rejects,
                                    &stats.off_target,
                                    &stats.unreachable,
                                    &stats.pruned,
                                    &stats.not_force_closure,
                                    &stats.filtered};
    if (o.verdict != Verdict::force_closure) {
      ++*rejects[int(o.verdict)];
      return;
    }
    const double epsilon = o.grasp.quality.epsilon;
    const bool entered = ranked.size() < std::size_t(options.count) || epsilon > ranked.front();
    // A tie with a ranked grasp is, but for rounding, its copy under a symmetry of the object (a lathed
    // bottle turned by its facet angle): its neighbours are the copies of the neighbours already queued.
    const auto near = std::lower_bound(ranked.begin(), ranked.end(), epsilon * (1 - 1e-6));
    const bool tie = near != ranked.end() && *near <= epsilon * (1 + 1e-6);
    const bool improves = !tie && (ranked.empty() || epsilon > ranked.back());
    ++stats.force_closure;
    if (weak_directions.size() < kFixedDirections + 64)
      weak_directions.push_back(o.weakest);
    else
      weak_directions[kFixedDirections + stats.force_closure % 64] = o.weakest;
    ranked.insert(std::upper_bound(ranked.begin(), ranked.end(), epsilon), epsilon);
    if (ranked.size() > std::size_t(options.count)) ranked.erase(ranked.begin());
    const auto at = std::find_if(best.begin(), best.end(),
                                 [&](const PlannedGrasp& g) { return g.quality.epsilon < epsilon; });
    if (at - best.begin() < options.count) {
      best.insert(at, std::move(o.grasp));
      if (best.size() > std::size_t(options.count)) best.pop_back();
    }
    if (improves) unchanged = 0;
    if (entered && !tie) {
      const std::vector<int> around = candidates.neighbours(id);
      for (auto it = around.rbegin(); it != around.rend(); ++it)
        if (!visited[*it]) next_up.push_back(*it);
    }
  }
};

GraspPlanner::GraspPlanner(const HandModel& hand, const GraspTarget& target, const Obstacles& obstacles,
                           const PlannerOptions& options) {
  if (!target.surface) throw Error("plan_grasps: no target surface");
  if (options.count < 1) throw Error("plan_grasps: count must be at least 1");
  state_ = std::make_unique<State>(hand, target, obstacles, options);
}

GraspPlanner::~GraspPlanner() = default;

bool GraspPlanner::step() {
  State& s = *state_;
  std::size_t room = s.batch_size;
  if (s.options.max_candidates)
    room = std::min(room, s.options.max_candidates - std::min(s.options.max_candidates, s.stats.candidates));
  if (s.patience && !s.ranked.empty()) {
    // Patience, or where grasps are rare (a person's arm and hand) three times what a grasp has cost so far,
    // up to ten times the patience.
    const std::size_t rare = 3 * s.stats.candidates / std::max<std::size_t>(1, s.stats.force_closure);
    const std::size_t wait = std::clamp(rare, s.patience, 10 * s.patience);
    room = std::min(room, wait - std::min(wait, s.unchanged));
  }
  if (s.options.give_up && s.ranked.empty())
    room = std::min(room, s.options.give_up - std::min(s.options.give_up, s.stats.candidates));
  s.batch.clear();
  while (s.batch.size() < room) {
    const int id = s.next_candidate();
    if (id < 0) break;
    s.visited[id] = true;
    s.batch.push_back(id);
  }
  if (s.batch.empty()) return false;
  const std::optional<double> threshold = s.ranked.size() == std::size_t(s.options.count)
                                              ? std::optional<double>(s.ranked.front())
                                              : std::nullopt;
  s.outcomes.assign(s.batch.size(), Evaluation{});
  // Those that still have to approach take longest: they start first, so the threads finish together.
  s.order.resize(s.batch.size());
  std::iota(s.order.begin(), s.order.end(), 0);
  std::stable_partition(s.order.begin(), s.order.end(),
                        [&](int k) { return s.evaluator.approach_pending(s.batch[k]); });
  s.parallel.run(s.batch.size(), [&](std::size_t i, int thread) {
    const int k = s.order[i];
    s.outcomes[k] = s.evaluator.evaluate(s.batch[k], threshold, s.weak_directions, s.workspaces[thread]);
  });
  for (std::size_t k = 0; k < s.batch.size(); ++k) s.take(s.batch[k], s.outcomes[k]);
  return true;
}

void GraspPlanner::run() {
  while (step()) {
  }
}

PlanResult GraspPlanner::result() const {
  PlanResult out{state_->best, state_->stats};
  if (state_->options.volumes) {
    WrenchSpaceEvaluator evaluator;
    std::vector<Contact> contacts;
    for (PlannedGrasp& g : out.grasps) {
      contacts.clear();
      for (const FingerContact& c : g.contacts) contacts.push_back(c.contact);
      g.quality = evaluator.evaluate(contacts, state_->options.wrench);
    }
  }
  return out;
}

PlanResult plan_grasps(const HandModel& hand, const GraspTarget& target, const Obstacles& obstacles,
                       const PlannerOptions& options) {
  GraspPlanner planner(hand, target, obstacles, options);
  planner.run();
  return planner.result();
}

}  // namespace graspkit::grasp
