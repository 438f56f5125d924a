// The grasp planner (paper Algorithm 1): the candidates of grasp_candidates.h, each judged by
// grasp_evaluator.h, visited in a seeded random order with a local search from every grasp that enters the
// ranking, ranked by ε, stopped by patience. GraspPlanner is the reusable object (step it, stop it, read what
// it has); plan_grasps runs one to the end.
#pragma once

#include "../hands/hand_model.h"
#include "../kinematics/hand_collision.h"
#include "grasp_candidates.h"
#include "grasp_evaluator.h"
#include "planner_options.h"

#include <memory>
#include <vector>

namespace graspkit::grasp {

struct PlanStatistics {
  std::size_t candidates = 0;         // grasp candidates evaluated
  std::size_t kinematic_rejects = 0;  // a ray or finger missed, an opening or joint limit, a finger blocked
  std::size_t collision_rejects = 0;  // a link enters the object or an obstacle
  std::size_t off_target = 0;         // a contact outside the target component
  std::size_t unreachable = 0;        // the arm cannot carry the palm there
  std::size_t not_force_closure = 0;  // including degenerate contact sets
  std::size_t filtered = 0;           // force closure, but PlannerOptions::filter refused it
  std::size_t force_closure = 0;
  std::size_t pruned = 0;  // ε bounded below the count-th best without a hull (branch and bound)
  PlanStatistics& operator+=(const PlanStatistics& other);
};

struct PlanResult {
  std::vector<PlannedGrasp> grasps;  // best ε first
  PlanStatistics statistics;
};

/// One plan of `hand` on `target` amid `obstacles`, candidate batch by candidate batch. Candidates go in
/// batches of a fixed size, evaluated in parallel and then taken in order, so the plan is the same for any
/// thread count. Everything is kept by reference and must outlive the planner.
class GraspPlanner {
 public:
  GraspPlanner(const HandModel& hand, const GraspTarget& target, const Obstacles& obstacles,
               const PlannerOptions& options);
  ~GraspPlanner();
  GraspPlanner(const GraspPlanner&) = delete;
  GraspPlanner& operator=(const GraspPlanner&) = delete;

  /// Evaluates and ranks the next batch; false once the plan is over (the best grasp unchanged for `patience`
  /// candidates, `max_candidates` reached, or every candidate seen).
  bool step();
  /// Steps to the end.
  void run();
  /// The best `count` grasps so far, best first (with their hull volumes when the options ask), and the
  /// statistics.
  PlanResult result() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Plans grasps of `hand` on `target` amid `obstacles`. Deterministic for a seed.
PlanResult plan_grasps(const HandModel& hand, const GraspTarget& target, const Obstacles& obstacles,
                       const PlannerOptions& options);

}  // namespace graspkit::grasp
