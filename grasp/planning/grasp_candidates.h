// The candidates of Algorithm 1: what is grasped (the object, or one component of its decomposition), and the
// grasp frames — the first at the centre of mass, then displaced along each inertial axis, then through
// seeded surface points (48 for gripper3; for an articulated hand not on an arm 4, and 8 spread over thin
// material), approaching along each of the six axis directions (and, for a hand not on an arm, along the
// surface at the points on thin material, towards the centre of mass and square to that),
// turned about the approach — times the hand's postures and standoffs, numbered, each with its neighbours
// for the planner's local search.
#pragma once

#include "../../decomposition/inertial_decomposition.h"
#include "../../geometry/mass_properties.h"
#include "../../geometry/plane_split.h"
#include "../../geometry/surface_queries.h"
#include "../hands/hand_model.h"

#include <cstdint>
#include <vector>

namespace graspkit::grasp {

/// What is grasped. Frames come from the target's own mass properties; the hand touches, and must not enter,
/// the whole `surface`.
struct GraspTarget {
  const geometry::SurfaceQueries* surface = nullptr;  // not owned; closed: the whole object
  Vec3 center_of_mass = Vec3::Zero();
  geometry::PrincipalFrame frame;
  // Column 0: reach along −axis k, column 1: along +axis k (row k).
  Eigen::Matrix<double, 3, 2> extent = Eigen::Matrix<double, 3, 2>::Zero();
  /// Where contacts may lie: normal · (x − point) ≤ 0 for every plane (a component's cuts); empty: anywhere.
  std::vector<geometry::Plane> region;
  double far = 1;  // how far back along its approach the open hand starts: beyond the whole object

  /// Mass properties and extents of `surface` (which must stay alive).
  static GraspTarget of(const geometry::SurfaceQueries& surface);
  /// One component of the decomposition of `object`: frames from the component's mass properties and extents,
  /// contacts on the object's own surface within the component (never on a cut's cap).
  static GraspTarget of_component(const geometry::SurfaceQueries& object,
                                  const decomposition::Component& component);
  /// Whether p lies in the region.
  bool admits_contact(const Vec3& p) const;
};

/// Where the approach line passes, along which axis direction, turned how far about it.
struct GraspFrame {
  Vec3 origin;
  Vec3 approach;
  Vec3 reference;  // the hand's x axis before turning
  double turn;
  /// The frame's pose with its origin at `origin`: z along the approach, x the turned reference.
  Pose pose(const Vec3& origin) const;
};

struct Candidate {
  int frame, posture, standoff;
};

/// Every candidate of the sampling, numbered frame by frame (frames go direction by direction, origin by
/// origin, turn by turn), posture by posture, standoff by standoff. Deterministic for a seed.
class CandidateSpace {
 public:
  /// `rotations` about each approach axis and `displacements` (fractions of the extent along each axis): the
  /// hand's sampling where 0 or empty. `extra_directions` approach too, after the six inertial ones (an arm's
  /// easiest approaches: ReachabilityFilter::approach_directions), each with three turn combs a third of a
  /// step apart (what an arm reaches may be a narrow band of turns).
  CandidateSpace(const HandModel& hand, const GraspTarget& target, std::uint64_t seed, int rotations,
                 const std::vector<double>& displacements, const std::vector<Vec3>& extra_directions = {});

  int size() const { return int(frames_.size()) * postures_ * standoffs_; }
  int postures() const { return postures_; }
  Candidate operator[](int id) const {
    return {id / (postures_ * standoffs_), (id / standoffs_) % postures_, id % standoffs_};
  }
  int id(const Candidate& c) const { return (c.frame * postures_ + c.posture) * standoffs_ + c.standoff; }
  const GraspFrame& frame(int index) const { return frames_[index]; }
  int frames() const { return int(frames_.size()); }
  /// Frames come direction by direction, origin by origin (the centre of mass first), turn by turn.
  int directions() const { return origins_ ? int(frames_.size()) / (origins_ * rotations_) : 0; }
  int rotations() const { return rotations_; }
  int frame_index(int direction, int origin, int rotation) const {
    return index(direction, origin, rotation);
  }
  /// The direction and turn of a frame.
  std::pair<int, int> direction_and_turn(int frame) const {
    return {frame / (origins_ * rotations_), frame % rotations_};
  }
  /// The candidates next to `id` (next turn either way, neighbouring posture and standoff, the two nearest
  /// other origins), in the order a local search from `id` visits them.
  std::vector<int> neighbours(int id) const;
  /// What a plan visits first: each turn of each extra direction at the centre of mass (a seeded posture and
  /// standoff each); empty without extra directions.
  std::vector<int> leading(std::uint64_t seed) const;

 private:
  int index(int direction, int origin, int rotation) const {
    return (direction * origins_ + origin) * rotations_ + rotation;
  }
  std::vector<GraspFrame> frames_;
  int origins_ = 0, rotations_ = 0;             // per direction, per origin
  std::vector<std::vector<int>> near_origins_;  // per direction × origin: the two nearest other origins
  std::vector<int> leading_directions_;         // the extra directions' indices
  int postures_ = 1, standoffs_ = 1;
};

}  // namespace graspkit::grasp
