// Robust grasp quality (Dex-Net's, SPEC §15): how a grasp's force closure and ε survive the errors a robot
// makes in placing its hand and the friction it guesses. The hand pose is perturbed, the fingers close again
// from the open posture, μ is drawn anew; the answer is the share of samples in force closure and ε's mean
// and tenth percentile.
#pragma once

#include "../kinematics/hand_collision.h"
#include "grasp_evaluator.h"
#include "planner_options.h"

#include <cstdint>

namespace graspkit {
class ParallelFor;
}  // namespace graspkit

namespace graspkit::grasp {

struct RobustOptions {
  int samples = 100;
  std::uint64_t seed = 1;
  double translation = 0.005;  // σ of each coordinate of the palm's position (m)
  double rotation = 0.05;  // σ of each component of its turn (rad, axis times angle, about the palm's origin)
  double mu_sigma = 0.1;   // σ of μ about the plan's
  double min_mu = 0.05;    // μ drawn below this is this
};

struct RobustQuality {
  int samples = 0;
  double p_force_closure = 0;  // share of the samples in force closure
  double epsilon_mean = 0;  // over all samples, 0 where a finger misses or the grasp is not in force closure
  double epsilon_p10 = 0;   // the tenth percentile of the same
};

/// The robust quality of `grasp` by `hand` on `world`'s object with the plan's `planner` options (wrench
/// space, soft contacts). Sample k of grasp `stream` draws from its own seeded generator: the same answer for
/// any thread count (samples run on `pool` when given).
RobustQuality robust_quality(const HandModel& hand, const PlannedGrasp& grasp, const CollisionWorld& world,
                             const PlannerOptions& planner, const RobustOptions& options,
                             std::uint64_t stream = 0, ParallelFor* pool = nullptr);

}  // namespace graspkit::grasp
