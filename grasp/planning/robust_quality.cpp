#include "robust_quality.h"

#include "../../common/error.h"
#include "../../common/parallel_for.h"
#include "../hands/finger_contacts.h"

#include <algorithm>
#include <random>

namespace graspkit::grasp {

namespace {

// The contacts of the hand closed again with its palm moved by `moved` (a world transform): articulated
// fingers close from the open posture (parallel jaws centring first); gripper3's fingertips are placed again
// about the moved first contact (P1: the ray from just inside it along the closing direction leaves the
// object there). Empty when a finger is blocked, or misses where the hand needs it.
std::optional<std::vector<FingerContact>> closed_again(const HandModel& hand, const PlannedGrasp& grasp,
                                                       const Pose& moved, const CollisionWorld& world) {
  if (hand.contact_model == ContactModel::gripper3) {
    if (grasp.contacts.empty()) return std::nullopt;
    const Vec3 closing = grasp.closing.norm() > 0 ? grasp.closing : Vec3(-grasp.hand_pose.linear().col(0));
    const Vec3 inside = grasp.contacts.front().contact.position - 1e-4 * closing;
    const auto placed = place_gripper3(hand, *world.object, moved * inside, moved.linear() * grasp.approach,
                                       moved.linear() * closing);
    if (!placed) return std::nullopt;
    return placed->contacts;
  }
  const Posture& posture = hand.posture(grasp.posture);
  std::vector<double> values = hand.open_configuration(posture);
  Pose palm = moved * grasp.hand_pose;
  for (std::size_t f = 0; f < hand.fingers.size(); ++f) {
    const std::optional<Pose> centred = centre_jaws(hand, posture, int(f), palm, values, world);
    if (!centred) return std::nullopt;
    palm = *centred;
  }
  std::vector<FingerContact> contacts;
  for (std::size_t f = 0; f < hand.fingers.size(); ++f) {
    const ClosingResult closing = close_finger(hand, posture, int(f), palm, values, world);
    if (closing.outcome == FingerOutcome::blocked) return std::nullopt;
    if (hand.fingers[f].active && closing.outcome != FingerOutcome::touched && hand.fingers_must_touch)
      return std::nullopt;
    if (hand.fingers[f].active)
      contacts.insert(contacts.end(), closing.contacts.begin(), closing.contacts.end());
  }
  return contacts;
}

}  // namespace

RobustQuality robust_quality(const HandModel& hand, const PlannedGrasp& grasp, const CollisionWorld& world,
                             const PlannerOptions& planner, const RobustOptions& options,
                             std::uint64_t stream, ParallelFor* pool) {
  if (options.samples < 1) throw Error("robust quality needs at least one sample");
  if (!world.object) throw Error("robust quality: no object");
  std::vector<double> epsilon(std::size_t(options.samples), 0.0);
  std::vector<char> closure(std::size_t(options.samples), 0);
  const auto sample = [&](std::size_t k, int) {
    std::seed_seq seeds{std::uint32_t(options.seed), std::uint32_t(options.seed >> 32), std::uint32_t(stream),
                        std::uint32_t(k)};
    std::mt19937_64 random(seeds);
    std::normal_distribution<double> normal(0.0, 1.0);
    Vec3 shift, turn;
    for (int i = 0; i < 3; ++i) shift[i] = options.translation * normal(random);
    for (int i = 0; i < 3; ++i) turn[i] = options.rotation * normal(random);
    const double mu = std::max(options.min_mu, planner.wrench.mu + options.mu_sigma * normal(random));
    // The palm turned about its own origin and shifted, as a world transform applied to the planned pose.
    const Vec3 origin = grasp.hand_pose.translation();
    Pose moved = Eigen::Translation3d(origin + shift) *
                 Eigen::AngleAxisd(turn.norm(), turn.norm() > 0 ? Vec3(turn.normalized()) : Vec3::UnitZ()) *
                 Eigen::Translation3d(-origin);
    const auto contacts = closed_again(hand, grasp, moved, world);
    if (!contacts || contacts->empty()) return;
    std::vector<Contact> set;
    using Soft = PlannerOptions::SoftContacts;
    for (const FingerContact& c : *contacts) {
      set.push_back(c.contact);
      set.back().torsion =
          planner.soft_contacts == Soft::all || (planner.soft_contacts == Soft::pads && c.pad)
              ? planner.torsion
              : 0.0;
    }
    WrenchSpaceOptions wrench = planner.wrench;
    wrench.mu = mu;
    WrenchSpaceEvaluator evaluator;
    const GraspQuality q = evaluator.evaluate(set, wrench, false);
    closure[k] = q.force_closure;
    if (q.force_closure) epsilon[k] = q.epsilon;
  };
  if (pool)
    pool->run(std::size_t(options.samples), sample);
  else
    for (std::size_t k = 0; k < std::size_t(options.samples); ++k) sample(k, 0);
  RobustQuality out;
  out.samples = options.samples;
  for (std::size_t k = 0; k < epsilon.size(); ++k)
    out.p_force_closure += closure[k], out.epsilon_mean += epsilon[k];
  out.p_force_closure /= double(options.samples);
  out.epsilon_mean /= double(options.samples);
  std::vector<double> sorted = epsilon;
  std::sort(sorted.begin(), sorted.end());
  out.epsilon_p10 = sorted[std::size_t(0.1 * double(sorted.size() - 1))];
  return out;
}

}  // namespace graspkit::grasp
