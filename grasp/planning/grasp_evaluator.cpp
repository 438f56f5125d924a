#include "grasp_evaluator.h"

#include <cmath>

namespace graspkit::grasp {

GraspEvaluator::GraspEvaluator(const HandModel& hand, const GraspTarget& target,
                               const CandidateSpace& candidates, const Obstacles& obstacles,
                               const PlannerOptions& options)
    : hand_(hand), target_(target), candidates_(candidates), options_(options) {
  world_.object = target.surface;
  world_.obstacles = obstacles;
  world_.object_tolerance = options.object_tolerance;
  world_.obstacle_tolerance = options.obstacle_tolerance;
  gripper_ = hand.contact_model == ContactModel::gripper3;
  moved_by_fingers_.assign(hand.links.size(), false);
  if (!gripper_)
    for (const Finger& f : hand.fingers)
      for (int l : f.links) moved_by_fingers_[l] = true;
  approach_travel_.assign(std::size_t(candidates.frames()) * candidates.postures(),
                          std::numeric_limits<double>::quiet_NaN());
}

// Every sphere of the links no finger moves (the palm, the Barrett knuckles) and, for gripper3, of all links:
// down each link's sphere tree, a node that keeps clear clearing all below it.
bool GraspEvaluator::links_admitted(const std::vector<Pose>& poses) const {
  for (std::size_t l = 0; l < hand_.links.size();
       ++l)  // one point of the hand outside the obstacles (see admits)
    if (!hand_.links[l].spheres.empty()) {
      if (world_.inside_obstacle(poses[l] * hand_.links[l].spheres.front().center)) return false;
      break;
    }
  for (std::size_t l = 0; l < hand_.links.size(); ++l)
    if (!moved_by_fingers_[l] && !world_.admits_tree(hand_.links[l].tree, poses[l])) return false;
  return true;
}

// Branch and bound: a candidate whose ε is bounded (along the weakest directions of the grasps seen so far)
// below the threshold cannot enter the ranking and needs no hull; the steered hull of the others is given up
// as soon as one of its facets bounds ε below it. A force-closure grasp that would enter it must then be
// reachable.
Evaluation GraspEvaluator::judge(PlannedGrasp&& grasp, std::optional<double> threshold,
                                 const std::vector<Wrench>& directions, Workspace& workspace) const {
  Evaluation out;
  using Soft = PlannerOptions::SoftContacts;
  for (FingerContact& c : grasp.contacts)
    c.contact.torsion = options_.soft_contacts == Soft::all || (options_.soft_contacts == Soft::pads && c.pad)
                            ? options_.torsion
                            : 0.0;
  for (const FingerContact& c : grasp.contacts)
    if (!target_.admits_contact(c.contact.position)) {
      out.verdict = Verdict::off_target;
      return out;
    }
  workspace.contacts.clear();
  for (const FingerContact& c : grasp.contacts) workspace.contacts.push_back(c.contact);
  const bool prune = options_.wrench.norm == WrenchNorm::l1;
  if (prune && threshold &&
      workspace.wrench.epsilon_at_most(workspace.contacts, options_.wrench, directions, *threshold)) {
    out.verdict = Verdict::pruned;
    return out;
  }
  const std::optional<GraspQuality> quality = workspace.wrench.evaluate_above(
      workspace.contacts, options_.wrench, threshold.value_or(-std::numeric_limits<double>::infinity()));
  if (!quality) {
    out.verdict = Verdict::pruned;
    return out;
  }
  grasp.quality = *quality;
  if (!grasp.quality.force_closure) {
    out.verdict = Verdict::not_force_closure;
    return out;
  }
  if (options_.reachability) {
    grasp.arm = options_.reachability->reach(grasp.hand_pose, world_);
    if (!grasp.arm) {
      out.verdict = Verdict::unreachable;
      return out;
    }
  }
  if (options_.filter && !options_.filter->accept(grasp)) {
    out.verdict = Verdict::filtered;
    return out;
  }
  out.verdict = Verdict::force_closure;
  out.weakest = workspace.wrench.weakest_direction();
  out.grasp = std::move(grasp);
  return out;
}

Evaluation GraspEvaluator::gripper3_candidate(const GraspFrame& frame, std::optional<double> threshold,
                                              const std::vector<Wrench>& directions,
                                              Workspace& workspace) const {
  Evaluation rejected;
  const Vec3 closing = frame.pose(Vec3::Zero()).linear().col(0);
  auto placement = place_gripper3(hand_, *target_.surface, frame.origin, frame.approach, closing);
  if (!placement) return rejected;
  if (!links_admitted(hand_.link_poses(placement->palm, placement->values))) {
    rejected.verdict = Verdict::collision;
    return rejected;
  }
  if (options_.reachability && !options_.reachability->may_reach(placement->palm)) {
    rejected.verdict = Verdict::unreachable;
    return rejected;
  }
  PlannedGrasp grasp{{},
                     placement->palm,
                     placement->values,
                     std::move(placement->contacts),
                     hand_.postures.front().name,
                     frame.approach,
                     std::nullopt,
                     closing};
  return judge(std::move(grasp), threshold, directions, workspace);
}

Evaluation GraspEvaluator::evaluate(int id, std::optional<double> threshold,
                                    const std::vector<Wrench>& directions, Workspace& workspace) const {
  const Candidate candidate = candidates_[id];
  const GraspFrame& frame = candidates_.frame(candidate.frame);
  if (gripper_) return gripper3_candidate(frame, threshold, directions, workspace);

  // Articulated hand: the open hand came from afar along the approach line until a link touched the object
  // (or an obstacle: a pinch from above stops on the table); it backs off by the standoff.
  Evaluation rejected;
  const Posture& posture = hand_.postures[candidate.posture];
  std::vector<double> values = hand_.open_configuration(posture);
  const Pose start = frame.pose(frame.origin - target_.far * frame.approach) * posture.approach.inverse();
  double travel = approach_travel_[std::size_t(candidate.frame) * candidates_.postures() + candidate.posture];
  if (std::isnan(travel))
    rejected.travel = travel =
        approach_until_contact(hand_, values, start, frame.approach, 2 * target_.far, world_).value_or(-1.0);
  if (travel < 0) return rejected;
  Pose palm = Eigen::Translation3d((travel - hand_.standoffs[candidate.standoff]) * frame.approach) * start;
  for (std::size_t f = 0; f < hand_.fingers.size(); ++f) {  // a parallel gripper centres itself on the object
    const std::optional<Pose> centred = centre_jaws(hand_, posture, int(f), palm, values, world_);
    if (!centred) return rejected;
    palm = *centred;
  }
  if (!links_admitted(hand_.link_poses(palm, values))) {
    rejected.verdict = Verdict::collision;
    return rejected;
  }
  if (options_.reachability && !options_.reachability->may_reach(palm)) {
    rejected.verdict = Verdict::unreachable;
    return rejected;
  }
  // Stopped short of the object (by an obstacle), farther than a finger reaches: no finger can touch it.
  int hint = -1;
  if (world_.object->clearance_bound((palm * posture.approach).translation(), 0.0, 0.25, hint) >
      posture.reach)
    return rejected;
  PlannedGrasp grasp;
  for (std::size_t f = 0; f < hand_.fingers.size(); ++f) {
    const ClosingResult closing = close_finger(hand_, posture, int(f), palm, values, world_);
    // A passive finger may come to rest on an obstacle (the table); an active one must reach the object
    // unless the hand lets a finger close past it (HandModel::fingers_must_touch).
    if (closing.outcome == FingerOutcome::blocked) return rejected;
    if (hand_.fingers[f].active && closing.outcome != FingerOutcome::touched && hand_.fingers_must_touch)
      return rejected;
    if (!hand_.fingers[f].active) continue;
    for (const FingerContact& c : closing.contacts)
      if (!target_.admits_contact(c.contact.position)) {
        rejected.verdict = Verdict::off_target;  // on another component: the other fingers need not close
        return rejected;
      }
    grasp.contacts.insert(grasp.contacts.end(), closing.contacts.begin(), closing.contacts.end());
  }
  grasp.hand_pose = palm;
  grasp.joints = std::move(values);
  grasp.posture = posture.name;
  grasp.approach = frame.approach;
  Evaluation judged = judge(std::move(grasp), threshold, directions, workspace);
  judged.travel = rejected.travel;
  return judged;
}

bool GraspEvaluator::approach_pending(int id) const {
  if (gripper_) return false;
  const Candidate c = candidates_[id];
  return std::isnan(approach_travel_[std::size_t(c.frame) * candidates_.postures() + c.posture]);
}

void GraspEvaluator::remember(int id, const Evaluation& evaluation) {
  if (std::isnan(evaluation.travel)) return;
  const Candidate c = candidates_[id];
  approach_travel_[std::size_t(c.frame) * candidates_.postures() + c.posture] = evaluation.travel;
}

}  // namespace graspkit::grasp
