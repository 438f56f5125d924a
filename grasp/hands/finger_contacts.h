// Where a hand's fingers touch the object (paper §III.B.1–2 and SPEC §5).
//
// Articulated fingers (Barrett, human): each finger closes along its coupled joints until one of its links
// touches. The paper intersects the maximal- and minimal-extension circles with one facet and solves eq. 7
// (eq. 8 for the human finger) on the line P1P2 that facet cuts from the closing plane. Here the first touch
// is found rigorously by conservative advancement — every step is no longer than the clearance over the
// fastest a link point can move — so no facet and no link is passed through; eq. 7 is then solved with NLopt
// on the touching facet's line for the joint angle. Jaws that slide (prismatic joints) move their links along
// fixed lines: their first touch is a cast of each link's sphere tree against the mesh, exact and at once.
// Links are capsules (fingertips are their end caps), so a contact is the closest surface point to the
// touching sphere and its normal the direction from that point to the centre. The gripper3 fingertips are
// placed by the rays and the circle of SPEC §5.
#pragma once

#include "../kinematics/hand_collision.h"
#include "../wrench/wrench_space.h"
#include "hand_model.h"

#include <optional>
#include <vector>

namespace graspkit::grasp {

struct FingerContact {
  Contact contact;
  int finger = -1;   // index into HandModel::fingers
  int link = -1;     // the link that touches
  bool pad = false;  // one of several contacts of a link face lying against the object (HandModel::pads)
};

enum class FingerOutcome {
  touched,     // a link touches the object
  missed,      // the finger closed to its limit without touching
  obstructed,  // an obstacle stopped it before the object did
  blocked,     // it starts (or would end) deeper in the object or an obstacle than the tolerances allow
};

struct ClosingResult {
  FingerOutcome outcome = FingerOutcome::missed;
  std::vector<FingerContact> contacts;  // two when a breakaway finger's inner link stops first
};

/// Closes finger `finger` of `hand` (palm at `palm`) from `values` until it touches; `values` comes back with
/// the finger's joints at the touch (or at the limit). A pad touches along its area (HandModel::pads); a
/// second jaw that is then within 1e-6 m of the surface touches too.
ClosingResult close_finger(const HandModel& hand, const Posture& posture, int finger, const Pose& palm,
                           std::vector<double>& values, const CollisionWorld& world);

/// A parallel gripper (a finger whose drive moves two jaws, the second by mimic joints): the palm moved along
/// the line between the jaws so that both close onto the object at the same drive value, as a gripper centres
/// itself on what it holds (jaws that slide on one line: exactly, from one closing of each; jaws that turn:
/// to 1e-8 m, by a root search). The palm itself for other fingers; empty when a jaw misses or is
/// stopped, or no shift within half the opening makes them meet.
std::optional<Pose> centre_jaws(const HandModel& hand, const Posture& posture, int finger, const Pose& palm,
                                const std::vector<double>& values, const CollisionWorld& world);

/// How far the whole hand, its joints at `values`, can move from `start` along `direction` (up to `travel`)
/// before a link touches the object or an obstacle (the approach of a real hand: no link passes through
/// anything on the way). Empty when the hand would pass the object by, or starts in it.
std::optional<double> approach_until_contact(const HandModel& hand, const std::vector<double>& values,
                                             const Pose& start, const Vec3& direction, double travel,
                                             const CollisionWorld& world);

struct Gripper3Placement {
  Pose palm = Pose::Identity();
  std::vector<double> values;
  std::vector<FingerContact> contacts;  // P1, P2 (the two-tip finger), P3
};

/// SPEC §5: P1 is where the ray from `origin` along `closing` leaves the object, P2 where the circle of
/// radius = fingertip separation around P1 (in the plane normal to `approach`) meets it, P3 where the ray
/// from the middle of P1P2 across the object meets the far side. Empty when the rays miss, the opening is out
/// of range, a normal faces away from its finger, or the object stands in a fingertip's closing path.
std::optional<Gripper3Placement> place_gripper3(const HandModel& hand, const geometry::SurfaceQueries& object,
                                                const Vec3& origin, const Vec3& approach,
                                                const Vec3& closing);

}  // namespace graspkit::grasp
