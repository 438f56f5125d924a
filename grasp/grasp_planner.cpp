#include "grasp_planner.h"

#include "../common/error.h"
#include "../common/parallel_for.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <random>

namespace graspkit::grasp {
namespace {

// A grasp frame of Algorithm 1: where the approach line passes, along which axis direction, turned how far.
// Frames come direction by direction, origin by origin, turn by turn.
struct GraspFrame {
  Vec3 origin;
  Vec3 approach;
  Vec3 reference;  // the hand's x axis before turning
  double turn;
};

struct FrameGrid {
  std::vector<GraspFrame> frames;
  int origins = 0, rotations = 0;              // per direction, per origin
  std::vector<std::vector<int>> near_origins;  // per direction × origin: the two nearest other origins
  int index(int direction, int origin, int rotation) const { return (direction * origins + origin) * rotations + rotation; }
};

constexpr int kSurfaceAims = 48;

FrameGrid grasp_frames(const HandModel& hand, const GraspTarget& target, const PlannerOptions& options) {
  const bool gripper = hand.contact_model == ContactModel::gripper3;
  const int rotations = options.rotations > 0 ? options.rotations : hand.rotations;
  const std::vector<double>& fractions = options.displacements.empty() ? hand.displacements : options.displacements;
  std::mt19937_64 random(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double phase = unit(random);  // the seed turns the whole rotation comb
  const Eigen::Matrix3d& axes = target.frame.axes;
  FrameGrid grid;
  grid.rotations = rotations;
  // gripper3 also aims at points of the surface (area-weighted, seeded): thin parts off the principal axes, a
  // handle or a rim, get lines through them.
  std::vector<Vec3> surface_points;
  if (gripper) {
    const geometry::TriangleMesh& mesh = target.surface->mesh();
    std::vector<double> area(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      area[t] = (mesh.vertices[tri[1]] - mesh.vertices[tri[0]]).cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]]).norm();
    }
    std::discrete_distribution<std::size_t> pick(area.begin(), area.end());
    for (int i = 0; i < kSurfaceAims; ++i) {
      const auto& tri = mesh.triangles[pick(random)];
      double u = unit(random), v = unit(random);
      if (u + v > 1) u = 1 - u, v = 1 - v;
      const Vec3& a = mesh.vertices[tri[0]];
      surface_points.push_back(a + u * (mesh.vertices[tri[1]] - a) + v * (mesh.vertices[tri[2]] - a));
    }
  }
  for (int k = 0; k < 3; ++k)
    for (double sign : {1.0, -1.0}) {
      const Vec3 approach = sign * axes.col(k);
      const Vec3 reference = axes.col((k + 1) % 3);
      std::vector<Vec3> origins{target.center_of_mass};  // the first frame at the centre of mass
      for (int j = 0; j < 3; ++j) {
        // The palm of an articulated hand slides along the approach line: moving along it changes nothing.
        if (j == k && !gripper) continue;
        for (double f : fractions) {
          const double reach = f < 0 ? target.extent(j, 0) : target.extent(j, 1);
          const double jitter = 1 + 0.1 * (unit(random) - 0.5);
          origins.push_back(target.center_of_mass + f * jitter * reach * axes.col(j));
        }
      }
      origins.insert(origins.end(), surface_points.begin(), surface_points.end());
      grid.origins = int(origins.size());  // the same count for every direction
      for (std::size_t o = 0; o < origins.size(); ++o) {
        std::vector<int> others;
        for (std::size_t q = 0; q < origins.size(); ++q)
          if (q != o) others.push_back(int(q));
        std::sort(others.begin(), others.end(), [&](int a, int b) {
          return (origins[a] - origins[o]).squaredNorm() < (origins[b] - origins[o]).squaredNorm();
        });
        others.resize(std::min<std::size_t>(2, others.size()));
        grid.near_origins.push_back(others);
      }
      for (const Vec3& origin : origins)
        for (int r = 0; r < rotations; ++r)
          grid.frames.push_back({origin, approach, reference, 2 * M_PI * (r + phase) / rotations});
    }
  return grid;
}

// Directions of pure force and of pure torque, 48 each on a Fibonacci sphere: a projection of the wrench hull
// onto either subspace still holds the ball of radius ε, so the smallest support over them bounds ε from above,
// and tighter than single directions would.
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

Pose approach_pose(const GraspFrame& f, const Vec3& palm_origin) {
  const Vec3 z = f.approach.normalized();
  const Vec3 u = (f.reference - f.reference.dot(z) * z).normalized();
  const Vec3 x = std::cos(f.turn) * u + std::sin(f.turn) * z.cross(u);
  Pose p = Pose::Identity();
  p.linear() << x, z.cross(x), z;
  p.translation() = palm_origin;
  return p;
}

// Every sphere of the links no finger moves (the palm, the Barrett knuckles) and, for gripper3, of all links.
bool links_admitted(const HandModel& hand, const std::vector<Pose>& poses, const std::vector<bool>& checked,
                    const CollisionWorld& world) {
  if (world.inside_obstacle(poses[0] * hand.links[0].spheres.front().center)) return false;
  for (std::size_t l = 0; l < hand.links.size(); ++l) {
    if (checked[l] || hand.links[l].spheres.empty()) continue;
    if (world.admits({poses[l] * hand.links[l].bound().center, hand.links[l].bound().radius})) continue;  // all clear
    for (const Sphere& s : hand.links[l].spheres)
      if (!world.admits({poses[l] * s.center, s.radius})) return false;
  }
  return true;
}

void contact_list(const PlannedGrasp& grasp, std::vector<Contact>& out) {
  out.clear();
  for (const FingerContact& c : grasp.contacts) out.push_back(c.contact);
}

}  // namespace

GraspTarget GraspTarget::of(const geometry::SurfaceQueries& surface) {
  GraspTarget t;
  t.surface = &surface;
  const geometry::MassProperties mass = geometry::mass_properties(surface.mesh());
  if (!(mass.volume > 0)) throw Error("the object to grasp must be a closed, outward-oriented mesh with volume");
  t.center_of_mass = mass.center_of_mass;
  t.frame = geometry::principal_frame(mass.inertia);
  t.extent.setZero();
  for (const Vec3& v : surface.mesh().vertices) {
    const Vec3 local = t.frame.axes.transpose() * (v - t.center_of_mass);
    for (int k = 0; k < 3; ++k) {
      t.extent(k, 0) = std::max(t.extent(k, 0), -local[k]);
      t.extent(k, 1) = std::max(t.extent(k, 1), local[k]);
    }
  }
  return t;
}

PlanResult plan_grasps(const HandModel& hand, const GraspTarget& target, const Obstacles& obstacles,
                       const PlannerOptions& options) {
  if (!target.surface) throw Error("plan_grasps: no target surface");
  if (options.count < 1) throw Error("plan_grasps: count must be at least 1");
  CollisionWorld world;
  world.object = target.surface;
  world.obstacles = obstacles;
  world.object_tolerance = options.object_tolerance;
  world.obstacle_tolerance = options.obstacle_tolerance;

  const bool gripper = hand.contact_model == ContactModel::gripper3;
  const double far = 2 * (target.extent.col(0) + target.extent.col(1)).norm() + 1.0;
  std::vector<bool> moved_by_fingers(hand.links.size(), false);
  if (!gripper)
    for (const Finger& f : hand.fingers)
      for (int l : f.links) moved_by_fingers[l] = true;

  PlanResult result;
  PlanStatistics& stats = result.statistics;
  // Branch and bound: once `count` grasps are ranked, a candidate whose ε is bounded (along the weakest
  // directions of the grasps seen so far) below the count-th best cannot enter the list, and needs no hull; the
  // steered hull of the others is given up as soon as one of its facets bounds ε below it.
  std::vector<Wrench> weak_directions = subspace_directions();
  std::vector<double> ranked;  // the best ε so far, ascending, at most `count`
  const bool prune = options.wrench.norm == WrenchNorm::l1;

  // Every candidate of the sampling (frame × posture × standoff), visited in a seeded random order — the ranking
  // fills with good grasps early (so the bound prunes more) and a stopped plan has looked everywhere — except that
  // the neighbours of each grasp that enters the best `count` (next turn, origin, posture, standoff) come next: a
  // local search that climbs from every improvement.
  const FrameGrid grid = grasp_frames(hand, target, options);
  const std::vector<GraspFrame>& frames = grid.frames;
  const int postures = gripper ? 1 : int(hand.postures.size()), standoffs = gripper ? 1 : int(hand.standoffs.size());
  struct Candidate {
    int frame, posture, standoff;
  };
  const auto candidate_of = [&](int id) { return Candidate{id / (postures * standoffs), (id / standoffs) % postures, id % standoffs}; };
  const auto id_of = [&](const Candidate& c) { return (c.frame * postures + c.posture) * standoffs + c.standoff; };
  const int total = int(frames.size()) * postures * standoffs;
  std::vector<int> shuffled(total);
  std::iota(shuffled.begin(), shuffled.end(), 0);
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(options.seed ^ 0x9E3779B97F4A7C15ull));
  std::vector<bool> visited(total, false);
  std::vector<int> next_up;  // neighbours of ranked grasps, last pushed first
  const auto push_neighbours = [&](const Candidate& c) {
    const int per_direction = grid.origins * grid.rotations;
    const int direction = c.frame / per_direction, origin = (c.frame / grid.rotations) % grid.origins,
              rotation = c.frame % grid.rotations;
    std::vector<Candidate> around;
    for (int step : {-1, 1}) {
      around.push_back({grid.index(direction, origin, (rotation + step + grid.rotations) % grid.rotations), c.posture,
                        c.standoff});
      if (c.posture + step >= 0 && c.posture + step < postures) around.push_back({c.frame, c.posture + step, c.standoff});
      if (c.standoff + step >= 0 && c.standoff + step < standoffs) around.push_back({c.frame, c.posture, c.standoff + step});
    }
    for (int o : grid.near_origins[direction * grid.origins + origin])
      around.push_back({grid.index(direction, o, rotation), c.posture, c.standoff});
    for (auto it = around.rbegin(); it != around.rend(); ++it)
      if (!visited[id_of(*it)]) next_up.push_back(id_of(*it));
  };
  // How far the open hand of each frame × posture travels from afar until it touches (NaN: not yet known).
  std::vector<double> approach_travel(frames.size() * postures, std::numeric_limits<double>::quiet_NaN());
  const auto start_pose = [&](const GraspFrame& frame, const Posture& posture) {
    return Pose(approach_pose(frame, frame.origin - far * frame.approach) * posture.approach.inverse());
  };

  // One candidate, from its frame to its quality: what a worker thread does. It reads the ranking as it stood
  // when the batch began (`threshold`: the count-th best ε, or none) and writes nothing shared.
  enum class Verdict { kinematics, collision, pruned, not_force_closure, force_closure };  // rejects first
  struct Outcome {
    Verdict verdict = Verdict::kinematics;
    PlannedGrasp grasp;
    Wrench weakest = Wrench::Zero();
    double travel = std::numeric_limits<double>::quiet_NaN();  // the approach, when this candidate computed it
  };
  struct Worker {
    WrenchSpaceEvaluator evaluator;
    std::vector<Contact> contacts;
  };
  const auto judge = [&](PlannedGrasp&& grasp, std::optional<double> threshold, Worker& worker) {
    Outcome out;
    contact_list(grasp, worker.contacts);
    if (prune && threshold &&
        worker.evaluator.epsilon_at_most(worker.contacts, options.wrench, weak_directions, *threshold)) {
      out.verdict = Verdict::pruned;
      return out;
    }
    const std::optional<GraspQuality> quality = worker.evaluator.evaluate_above(
        worker.contacts, options.wrench, threshold.value_or(-std::numeric_limits<double>::infinity()));
    if (!quality) {
      out.verdict = Verdict::pruned;
      return out;
    }
    grasp.quality = *quality;
    out.verdict = grasp.quality.force_closure ? Verdict::force_closure : Verdict::not_force_closure;
    if (grasp.quality.force_closure) out.weakest = worker.evaluator.weakest_direction();
    out.grasp = std::move(grasp);
    return out;
  };
  const auto try_candidate = [&](int id, std::optional<double> threshold, Worker& worker) -> Outcome {
    const Candidate candidate = candidate_of(id);
    const GraspFrame& frame = frames[candidate.frame];
    Outcome rejected;
    if (gripper) {
      const Vec3 closing = approach_pose(frame, Vec3::Zero()).linear().col(0);
      auto placement = place_gripper3(hand, *target.surface, frame.origin, frame.approach, closing);
      if (!placement) return rejected;
      const std::vector<Pose> poses = hand.link_poses(placement->palm, placement->values);
      if (!links_admitted(hand, poses, moved_by_fingers, world)) {
        rejected.verdict = Verdict::collision;
        return rejected;
      }
      return judge({{}, placement->palm, placement->values, std::move(placement->contacts), hand.postures.front().name,
                    frame.approach},
                   threshold, worker);
    }
    // Articulated hand: the open hand came from afar along the approach line until a link touched the object (or
    // an obstacle: a pinch from above stops on the table); it backs off by the standoff.
    const Posture& posture = hand.postures[candidate.posture];
    std::vector<double> values = hand.open_configuration(posture);
    const Pose start = start_pose(frame, posture);
    double travel = approach_travel[candidate.frame * postures + candidate.posture];
    if (std::isnan(travel))
      rejected.travel = travel = approach_until_contact(hand, values, start, frame.approach, 2 * far, world).value_or(-1.0);
    if (travel < 0) return rejected;
    const Pose palm = Eigen::Translation3d((travel - hand.standoffs[candidate.standoff]) * frame.approach) * start;
    if (!links_admitted(hand, hand.link_poses(palm, values), moved_by_fingers, world)) {
      rejected.verdict = Verdict::collision;
      return rejected;
    }
    PlannedGrasp grasp;
    for (std::size_t f = 0; f < hand.fingers.size(); ++f) {
      const ClosingResult closing = close_finger(hand, posture, int(f), palm, values, world);
      // A passive finger may come to rest on an obstacle (the table); an active one must reach the object.
      if (closing.outcome == FingerOutcome::blocked) return rejected;
      if (hand.fingers[f].active && closing.outcome != FingerOutcome::touched) return rejected;
      if (hand.fingers[f].active)
        grasp.contacts.insert(grasp.contacts.end(), closing.contacts.begin(), closing.contacts.end());
    }
    grasp.hand_pose = palm;
    grasp.joints = std::move(values);
    grasp.posture = posture.name;
    grasp.approach = frame.approach;
    Outcome judged = judge(std::move(grasp), threshold, worker);
    judged.travel = rejected.travel;
    return judged;
  };

  // Candidates go in batches of a fixed size, computed in parallel and then taken in order, so the plan is the
  // same for any thread count. A batch (8: about one grasp's neighbourhood) is never larger than the patience
  // left. An exhaustive plan (gripper3's, microseconds a candidate) takes batches of 64: its answer does not depend
  // on the order, and waking the threads for every 8 would cost what they save. The approach travel cache is read
  // during a batch and filled after it (two candidates of one batch that share an unknown approach both compute it).
  std::optional<ParallelFor> own_pool;
  ParallelFor& parallel = options.pool ? *options.pool : own_pool.emplace(options.threads);
  std::vector<Worker> workers(parallel.threads());
  std::vector<int> batch, order;
  std::vector<Outcome> outcomes;
  std::size_t unchanged = 0;  // candidates since the best grasp last improved
  const std::size_t patience = options.patience ? *options.patience : hand.patience;
  const std::size_t batch_size = patience ? 8 : 64;
  for (std::size_t cursor = 0;;) {
    std::size_t room = batch_size;
    if (options.max_candidates) room = std::min(room, options.max_candidates - std::min(options.max_candidates, stats.candidates));
    if (patience && !ranked.empty()) room = std::min(room, patience - std::min(patience, unchanged));
    batch.clear();
    while (batch.size() < room) {
      int id = -1;
      while (id < 0 && !next_up.empty()) {
        id = next_up.back();
        next_up.pop_back();
        if (visited[id]) id = -1;
      }
      while (id < 0 && cursor < shuffled.size()) {
        id = shuffled[cursor++];
        if (visited[id]) id = -1;
      }
      if (id < 0) break;
      visited[id] = true;
      batch.push_back(id);
    }
    if (batch.empty()) break;
    const std::optional<double> threshold =
        ranked.size() == std::size_t(options.count) ? std::optional<double>(ranked.front()) : std::nullopt;
    outcomes.assign(batch.size(), Outcome{});
    // Those that still have to approach take longest: they start first, so the threads finish together.
    order.resize(batch.size());
    std::iota(order.begin(), order.end(), 0);
    if (!gripper)
      std::stable_partition(order.begin(), order.end(), [&](int k) {
        const Candidate c = candidate_of(batch[k]);
        return std::isnan(approach_travel[c.frame * postures + c.posture]);
      });
    parallel.run(batch.size(), [&](std::size_t i, int thread) {
      outcomes[order[i]] = try_candidate(batch[order[i]], threshold, workers[thread]);
    });

    // In order, as if one at a time: the ranking, the weakest directions, the local search, the patience.
    std::size_t* const rejects[] = {&stats.kinematic_rejects, &stats.collision_rejects, &stats.pruned,
                                    &stats.not_force_closure};  // by Verdict
    for (std::size_t k = 0; k < batch.size(); ++k) {
      Outcome& o = outcomes[k];
      const Candidate candidate = candidate_of(batch[k]);
      if (!std::isnan(o.travel)) approach_travel[candidate.frame * postures + candidate.posture] = o.travel;
      ++stats.candidates;
      ++unchanged;
      if (o.verdict != Verdict::force_closure) {
        ++*rejects[int(o.verdict)];
        continue;
      }
      const double epsilon = o.grasp.quality.epsilon;
      const bool entered = ranked.size() < std::size_t(options.count) || epsilon > ranked.front();
      // A tie with a ranked grasp is, but for rounding, its copy under a symmetry of the object (a lathed bottle
      // turned by its facet angle): its neighbours are the copies of the neighbours already queued.
      const auto near = std::lower_bound(ranked.begin(), ranked.end(), epsilon * (1 - 1e-6));
      const bool tie = near != ranked.end() && *near <= epsilon * (1 + 1e-6);
      const bool best = !tie && (ranked.empty() || epsilon > ranked.back());
      ++stats.force_closure;
      // The weakest direction of each ranked grasp joins the fixed ones (a ring of the last 64).
      if (weak_directions.size() < kFixedDirections + 64) weak_directions.push_back(o.weakest);
      else weak_directions[kFixedDirections + stats.force_closure % 64] = o.weakest;
      ranked.insert(std::upper_bound(ranked.begin(), ranked.end(), epsilon), epsilon);
      if (ranked.size() > std::size_t(options.count)) ranked.erase(ranked.begin());
      result.grasps.push_back(std::move(o.grasp));
      if (best) unchanged = 0;
      if (entered && !tie) push_neighbours(candidate);
    }
  }
  std::stable_sort(result.grasps.begin(), result.grasps.end(),
                   [](const PlannedGrasp& a, const PlannedGrasp& b) { return a.quality.epsilon > b.quality.epsilon; });
  if (result.grasps.size() > std::size_t(options.count)) result.grasps.resize(options.count);
  if (options.volumes)
    for (PlannedGrasp& g : result.grasps) {
      contact_list(g, workers.front().contacts);
      g.quality = workers.front().evaluator.evaluate(workers.front().contacts, options.wrench);
    }
  return result;
}

}  // namespace graspkit::grasp
