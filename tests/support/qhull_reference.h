// The reference the planners everyone knows use: Ferrari–Canny ε from qhull ("Qt"), as the acceptance checks
// compute it. Test oracle only: graspkit itself does not use qhull.
#pragma once

#include <graspkit/geometry/convex_hull_6d.h>

#include <string>
#include <vector>

namespace graspkit::testing {

struct QhullAnswer {
  std::string status;  // "ok", "not_fc" or "degenerate"
  double epsilon = 0, volume = 0;
};

QhullAnswer qhull_epsilon(const std::vector<geometry::Point6>& wrenches);

}  // namespace graspkit::testing
