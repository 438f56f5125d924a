// The 6D orientation predicate behind the wrench-space hull, filtered: for a facet (v0..v5) its cofactor
// normal a, so that orientation(p) = sign(a · (p − v0)) = sign det[v1−v0, …, v5−v0, p−v0]. Double evaluation
// with a permanent-based error bound first, then long double, then exact (CGAL::Mpzf); the exact stages run
// only when the ones before cannot decide.
#pragma once

#include <Eigen/Core>

#include <array>
#include <limits>

namespace graspkit::geometry::detail {

using Point6 = Eigen::Matrix<double, 6, 1>;

struct FilteredHyperplane {
  Point6 normal;         // cofactors in double
  double magnitude = 0;  // ∏ of the edges' 1-norms: bounds every cofactor's permanent, hence its rounding
};

/// Each term of the cofactor expansion is a product of six rounded differences, formed and summed in at most
/// 6 + 15 rounded operations: 40 units of roundoff times the permanent of the absolute values bound the
/// error, and the permanent is at most the product of the rows' 1-norms (`magnitude`, times |p − v0|₁ for the
/// last row). The sign of normal · (p − v0) where that bound decides it, else 0. Inline: the hull asks it
/// thousands of times.
template <typename T, typename Normal, typename Point>
int filtered_sign(const Normal& normal, T magnitude, const Point& v0, const Point& p) {
  T sum = 0, norm1 = 0;
  for (int k = 0; k < 6; ++k) {
    const T x = T(p[k]) - T(v0[k]);
    sum += normal[k] * x;
    norm1 += x < 0 ? -x : x;
  }
  const T bound =
      magnitude * norm1 * (40 * std::numeric_limits<T>::epsilon()) + std::numeric_limits<T>::min();
  return sum > bound ? 1 : sum < -bound ? -1 : 0;
}

/// Cofactor normal of the facet through the six points.
FilteredHyperplane facet_hyperplane(const std::array<const Point6*, 6>& facet);

/// Sign of det[v1−v0, …, v5−v0, p−v0]; `plane` must be facet_hyperplane(facet). With `exact`, the true sign
/// (the later stages run where the double filter cannot decide); without, 0 wherever the double evaluation is
/// within its error bound (about 1e-14 of the expansion's magnitude): "on the hyperplane, to rounding".
int orientation(const std::array<const Point6*, 6>& facet, const FilteredHyperplane& plane, const Point6& p,
                bool exact);
/// The double stage of orientation() alone: the sign where it is certain, else 0.
inline int filtered_orientation(const FilteredHyperplane& plane, const Point6& v0, const Point6& p) {
  return filtered_sign(plane.normal, plane.magnitude, v0, p);
}

}  // namespace graspkit::geometry::detail
