// One candidate of Algorithm 1, from its frame to its verdict: the open hand approaches until it touches and
// backs off by the standoff (articulated hands) or the fingertips are placed by rays and a circle (gripper3);
// contacts; the filters, cheapest first — kinematics, collision with the object beyond the contact tolerance
// and with the obstacles, contacts within the target's region, a cheap bound and the steered hull for force
// closure and ε, and the arm's reach when a robot carries the hand.
#pragma once

#include "../hands/finger_contacts.h"
#include "../kinematics/hand_collision.h"
#include "../wrench/wrench_space.h"
#include "grasp_candidates.h"
#include "planner_options.h"
#include "reachability.h"

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace graspkit::grasp {

struct PlannedGrasp {
  GraspQuality quality;
  Pose hand_pose = Pose::Identity();  // the palm link's frame in the world
  std::vector<double> joints;         // every joint of the hand, as HandModel::joints
  std::vector<FingerContact> contacts;
  std::string posture;
  Vec3 approach = Vec3::UnitZ();
  std::optional<ArmConfiguration> arm;  // when a robot carries the hand
  Vec3 closing = Vec3::Zero();          // gripper3: the direction its frame closed along (to place it again)
};

/// Rejections first, in the order the filters ask.
enum class Verdict {
  kinematics,         // a ray or finger missed, an opening or joint limit, a finger blocked
  collision,          // a link enters the object or an obstacle
  off_target,         // a contact lies outside the target's region (on another component)
  unreachable,        // the arm cannot carry the palm there
  pruned,             // ε bounded below the ranking's threshold
  not_force_closure,  // including degenerate contact sets
  filtered,           // PlannerOptions::filter refused it (it does not hold in physics)
  force_closure,
};

struct Evaluation {
  Verdict verdict = Verdict::kinematics;
  PlannedGrasp grasp;               // complete for force_closure
  Wrench weakest = Wrench::Zero();  // the outward normal of the wrench hull's facet nearest the origin
  double travel = std::numeric_limits<double>::quiet_NaN();  // the approach, when this evaluation computed it
};

class GraspEvaluator {
 public:
  /// Everything is kept by reference and must outlive the evaluator.
  GraspEvaluator(const HandModel& hand, const GraspTarget& target, const CandidateSpace& candidates,
                 const Obstacles& obstacles, const PlannerOptions& options);

  /// What one thread reuses from candidate to candidate.
  struct Workspace {
    WrenchSpaceEvaluator wrench;
    std::vector<Contact> contacts;
  };

  /// Evaluates candidate `id`. `threshold`: the ε a grasp must beat to enter the ranking (none while it is
  /// not full); `directions`: unit wrenches along which a cheap bound of ε is sought first. Writes nothing
  /// shared: threads evaluate the candidates of a batch at once, each with its own workspace.
  Evaluation evaluate(int id, std::optional<double> threshold, const std::vector<Wrench>& directions,
                      Workspace& workspace) const;
  /// Whether the open hand's approach for this candidate's frame and posture is still to be computed (such
  /// candidates take longest).
  bool approach_pending(int id) const;
  /// Keeps what an evaluation learnt that other candidates share (the approach of its frame and posture);
  /// call between batches, in order.
  void remember(int id, const Evaluation& evaluation);

  const CollisionWorld& world() const { return world_; }

 private:
  Evaluation judge(PlannedGrasp&& grasp, std::optional<double> threshold,
                   const std::vector<Wrench>& directions, Workspace& workspace) const;
  bool links_admitted(const std::vector<Pose>& poses) const;
  Evaluation gripper3_candidate(const GraspFrame& frame, std::optional<double> threshold,
                                const std::vector<Wrench>& directions, Workspace& workspace) const;

  const HandModel& hand_;
  const GraspTarget& target_;
  const CandidateSpace& candidates_;
  const PlannerOptions& options_;
  CollisionWorld world_;
  bool gripper_ = false;
  std::vector<bool> moved_by_fingers_;   // links whose collisions the finger closing checks
  std::vector<double> approach_travel_;  // per frame × posture; NaN: not yet known
};

}  // namespace graspkit::grasp
