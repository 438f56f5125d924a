// The grasp planner (paper Algorithm 1): grasp frames at the centre of mass and displaced along the inertial
// axes (for gripper3 also through surface points), approaching along each of the six axis directions, turned
// about the approach, with each posture (Barrett spreads, human τ, pinches) and standoff of the hand; the open
// hand approaches until it touches; contacts; filters, cheapest first (kinematics, collision with the object
// beyond the contact tolerance and with the obstacles, force closure); ranked by ε, with a local search from
// every grasp that enters the ranking.
#pragma once

#include "../geometry/mass_properties.h"
#include "finger_contacts.h"
#include "hand_collision.h"
#include "hand_model.h"
#include "wrench_space.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace graspkit {
class ParallelFor;
}  // namespace graspkit

namespace graspkit::grasp {

/// What is grasped: the object, or one component of its decomposition (then the wrench options still refer to
/// the whole object's centre of mass). Frames come from the target's own mass properties.
struct GraspTarget {
  const geometry::SurfaceQueries* surface = nullptr;  // not owned; closed
  Vec3 center_of_mass = Vec3::Zero();
  geometry::PrincipalFrame frame;
  // Column 0: reach along −axis k, column 1: along +axis k (row k).
  Eigen::Matrix<double, 3, 2> extent = Eigen::Matrix<double, 3, 2>::Zero();

  /// Mass properties and extents of `surface` (which must stay alive).
  static GraspTarget of(const geometry::SurfaceQueries& surface);
};

struct PlannerOptions {
  std::uint64_t seed = 1;
  int count = 10;                     // grasps to return, best first
  int rotations = 0;                  // about each approach axis; 0: the hand's sampling
  std::vector<double> displacements;  // fractions of the extent along each axis; empty: the hand's sampling
  std::size_t max_candidates = 0;     // 0: every candidate the sampling makes
  /// Stop once the best grasp has not improved over this many candidates (0: evaluate every candidate; unset:
  /// the hand's sampling.patience). Candidates are visited in a seeded random order, the neighbours of each grasp
  /// that enters the best `count` first, so a stopped plan has sampled the whole grid and climbed from its best.
  std::optional<std::size_t> patience;
  WrenchSpaceOptions wrench;          // centre and torque scale of the object held
  /// Also build the whole hull of each returned grasp for its volume (ε needs only the part around the origin;
  /// a whole hull of 6 Barrett contacts costs about as much as planning 30 candidates).
  bool volumes = false;
  /// Threads evaluating candidates (0: one per hardware thread). Candidates go in batches of a fixed size
  /// and their results are taken in order: the same plan for any thread count.
  int threads = 0;
  /// Or the threads of a pool the caller keeps (not owned; `threads` is then ignored): starting a thread costs
  /// 0.1-0.3 ms on a small VM, a few percent of a plan, and a caller planning many times (the interactive
  /// planner, a benchmark) starts them once.
  ParallelFor* pool = nullptr;
  double object_tolerance = 1e-3;     // how deep a link may enter the object
  double obstacle_tolerance = 0.0;
};

struct PlannedGrasp {
  GraspQuality quality;
  Pose hand_pose = Pose::Identity();  // the palm link's frame in the world
  std::vector<double> joints;         // every joint of the hand, as HandModel::joints
  std::vector<FingerContact> contacts;
  std::string posture;
  Vec3 approach = Vec3::UnitZ();
};

struct PlanStatistics {
  std::size_t candidates = 0;          // grasp candidates evaluated
  std::size_t kinematic_rejects = 0;   // a ray or finger missed, an opening or joint limit, a finger blocked
  std::size_t collision_rejects = 0;   // a link enters the object or an obstacle
  std::size_t not_force_closure = 0;   // including degenerate contact sets
  std::size_t force_closure = 0;
  std::size_t pruned = 0;              // ε bounded below the count-th best without a hull (branch and bound)
};

struct PlanResult {
  std::vector<PlannedGrasp> grasps;  // best ε first
  PlanStatistics statistics;
};

/// Plans grasps of `hand` on `target` amid `obstacles`. Deterministic for a seed.
PlanResult plan_grasps(const HandModel& hand, const GraspTarget& target, const Obstacles& obstacles,
                       const PlannerOptions& options);

}  // namespace graspkit::grasp
