// The 6D orientation predicate behind the wrench-space hull, filtered: for a facet (v0..v5) its cofactor normal
// a, so that orientation(p) = sign(a · (p − v0)) = sign det[v1−v0, …, v5−v0, p−v0]. Double evaluation with a
// permanent-based error bound first, then long double, then exact (CGAL::Mpzf); the exact stages run only when
// the ones before cannot decide.
#pragma once

#include <Eigen/Core>

#include <array>

namespace graspkit::geometry::detail {

using Point6 = Eigen::Matrix<double, 6, 1>;

struct FilteredHyperplane {
  Point6 normal;             // cofactors in double
  double magnitude = 0;      // ∏ of the edges' 1-norms: bounds every cofactor's permanent, hence its rounding
};

/// Cofactor normal of the facet through the six points.
FilteredHyperplane facet_hyperplane(const std::array<const Point6*, 6>& facet);

/// Sign of det[v1−v0, …, v5−v0, p−v0]; `plane` must be facet_hyperplane(facet). With `exact`, the true sign
/// (the later stages run where the double filter cannot decide); without, 0 wherever the double evaluation is
/// within its error bound (about 1e-14 of the expansion's magnitude): "on the hyperplane, to rounding".
int orientation(const std::array<const Point6*, 6>& facet, const FilteredHyperplane& plane, const Point6& p,
                bool exact);

}  // namespace graspkit::geometry::detail
