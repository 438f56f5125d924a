// Closed-form inverse kinematics of the Universal Robots arms (UR3/5/10/16 and their e-series): a standard-DH
// chain with α = (π/2, 0, 0, π/2, −π/2, 0), a1 = a4 = a5 = a6 = 0 and d2 = d3 = 0. Up to eight solutions: the
// shoulder left or right, the wrist up or down, the elbow up or down.
#pragma once

#include "../../kinematics/kinematic_tree.h"

#include <array>
#include <vector>

namespace graspkit::grasp::detail {

struct UrGeometry {
  double d1 = 0, a2 = 0, a3 = 0, d4 = 0, d5 = 0, d6 = 0;
};

/// Every (θ1, …, θ6), each in (−π, π], whose DH frame 6 is `flange` (in the base frame). Where the wrist is
/// singular (θ5 = 0) θ6 is taken as `theta6_if_free` (the rest value).
std::vector<std::array<double, 6>> ur_inverse(const UrGeometry& ur, const Pose& flange,
                                              double theta6_if_free);

}  // namespace graspkit::grasp::detail
