// The interactive planner (paper Algorithm 3, SPEC §6 and §10): two robots — or a robot and a person —
// holding one object at once, each on its own component of the object's inertial-axes decomposition, each arm
// reaching its grasp, the second keeping clear of the first.
//
// `stepwise` (the paper's Algorithm 3): cut the object through its centre of mass, plan robot 1 on one part
// and robot 2 on the other with robot 1 posed as an obstacle; failing that, robot 1's next grasps, the other
// assignment, the other inertial axes, then deeper cuts, until a pair is found or the tries run out.
// `complete`: decompose to the full depth first, plan each robot on every component on its own, then take the
// best pair of grasps on two different components whose robots keep clear of each other.
#pragma once

#include "../../geometry/plane_split.h"
#include "../../geometry/surface_queries.h"
#include "../robots/inverse_kinematics.h"
#include "../robots/robot_model.h"
#include "grasp_planner.h"

#include <array>
#include <string>
#include <vector>

namespace graspkit::grasp {

enum class HandoverStrategy { stepwise, complete };

/// The plan options a hand-over starts from: three grasps a plan, patience 10, give up after 1000 candidates
/// without a grasp.
PlannerOptions handover_planner_defaults();

struct HandoverOptions {
  HandoverStrategy strategy = HandoverStrategy::stepwise;
  int max_tries = 24;  // pairings of two components to robots (stepwise) or pairs of components (complete)
  int depth = 2;       // the deepest decomposition: levels of cuts
  double clearance = 0.01;  // the least distance between a link of one robot and a link of the other (m)
  /// stepwise: how many of the holding robot's best grasps are tried, each as the other's obstacle, before
  /// the other way round (its best first, then from a plan for this many those that reach least into the
  /// other component)
  int first_grasps = 3;
  /// Each robot's plans: seed, grasps per plan (`count`), patience, threads or pool. `wrench` must be the
  /// whole object's (every ε, and epsilon_both, refers to it); the reachability filter is set by the planner.
  /// By default a plan here stops after 10 candidates without improvement (a hand-over needs a good pair, not
  /// each hand's best grasp) and gives up after 1000 without any grasp (another pairing may do better).
  PlannerOptions planner = handover_planner_defaults();
  IkOptions ik;
};

/// A component of the decomposition as the answer names it.
struct HandoverComponent {
  std::string path;                     // as decomposition::Component::path ("0.1.0")
  std::vector<geometry::Plane> region;  // the component is the object where normal · (x − point) ≤ 0 for each
  double volume = 0;
  std::size_t triangles = 0;
};

struct HandoverResult {
  bool found = false;
  std::array<PlannedGrasp, 2> grasps;  // one per robot, in the order given, each with its arm's configuration
  std::array<int, 2> component = {-1, -1};    // each grasp's, into `components`
  std::vector<HandoverComponent> components;  // every component the planner made
  double clearance = 0;                       // least distance between the robots' collision spheres
  GraspQuality both;                          // the object held by both: ε of the contacts of both grasps
  int tries = 0;
  PlanStatistics statistics;                  // over every plan
  double time_cut_ms = 0, time_grasp_ms = 0;  // cutting; planning grasps and pairing them
};

/// Plans a hand-over of the closed, outward `object` between `first` and `second` (each at its base pose with
/// its hand) amid `environment`. Deterministic for a seed, whatever the thread count.
HandoverResult plan_handover(const RobotModel& first, const RobotModel& second,
                             const geometry::SurfaceQueries& object, const Obstacles& environment,
                             const HandoverOptions& options);

std::string to_string(HandoverStrategy strategy);

}  // namespace graspkit::grasp
