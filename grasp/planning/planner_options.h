// How the grasp planner (Algorithm 1) samples, filters, ranks and stops.
#pragma once

#include "../wrench/wrench_space.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace graspkit {
class ParallelFor;
}  // namespace graspkit

namespace graspkit::grasp {

class ReachabilityFilter;
struct PlannedGrasp;

/// A last test of a grasp that would enter the ranking, after force closure and reachability (the physics
/// test of physics/grasp_physics.h). Called from several threads at once; must answer the same for the same
/// grasp.
class GraspFilter {
 public:
  virtual ~GraspFilter() = default;
  virtual bool accept(const PlannedGrasp& grasp) const = 0;
};

struct PlannerOptions {
  std::uint64_t seed = 1;
  int count = 10;                     // grasps to return, best first
  int rotations = 0;                  // about each approach axis; 0: the hand's sampling
  std::vector<double> displacements;  // fractions of the extent along each axis; empty: the hand's sampling
  std::size_t max_candidates = 0;     // 0: every candidate the sampling makes
  /// Stop once the best grasp has not improved over this many candidates, or, where grasps are rare, over
  /// three times the candidates per grasp so far, up to ten times this (0: evaluate every candidate; unset:
  /// the hand's sampling.patience). Candidates are visited in a seeded random order, the neighbours of each
  /// grasp that enters the best `count` first, so a stopped plan has sampled the whole grid and climbed from
  /// its best.
  std::optional<std::size_t> patience;
  /// Stop once this many candidates have given no grasp at all (0: never): a target the hand cannot hold, or
  /// not amid these obstacles, is left early (the interactive planner then tries another pairing).
  std::size_t give_up = 0;
  WrenchSpaceOptions wrench;  // centre and torque scale of the object held (the whole object's)
  /// Also build the whole hull of each returned grasp for its volume (ε needs only the part around the
  /// origin; a whole hull of 6 Barrett contacts costs about as much as planning 30 candidates).
  bool volumes = false;
  /// Threads evaluating candidates (0: one per hardware thread). Candidates go in batches of a fixed size
  /// and their results are taken in order: the same plan for any thread count.
  int threads = 0;
  /// Or the threads of a pool the caller keeps (not owned; `threads` is then ignored): starting threads costs
  /// a few percent of a plan (README, Benchmarks), and a caller planning many times (the interactive planner,
  /// a benchmark) starts them once.
  ParallelFor* pool = nullptr;
  /// The arm that carries the hand (not owned; none: the hand alone). A force-closure grasp that would enter
  /// the ranking is kept only if the arm reaches it; the returned grasps carry the arm's configuration.
  const ReachabilityFilter* reachability = nullptr;
  /// Asked of each force-closure grasp that the arm reaches and that would enter the ranking (not owned;
  /// none: no such test). A grasp it refuses counts as `filtered`.
  const GraspFilter* filter = nullptr;
  /// Which contacts are soft (torsional friction, SPEC §14): those of pads (HandModel::pads), every one, or
  /// none.
  enum class SoftContacts { pads, all, none } soft_contacts = SoftContacts::pads;
  double torsion = kDefaultTorsion;  // a soft contact's torsional friction coefficient γ (m)
  double object_tolerance = 1e-3;    // how deep a link may enter the object
  double obstacle_tolerance = 0.0;
};

}  // namespace graspkit::grasp
