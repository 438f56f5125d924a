#include "hyperplane_6d.h"

#include <CGAL/Mpzf.h>

#include <cmath>
#include <limits>

namespace graspkit::geometry::detail {
namespace {

// Cofactors of the 5 x 6 matrix of rows e[0..4]: c[k] = (−1)^(5+k) det(e without column k), so that
// det[e; x] = Σ c[k] x[k]. The minors are expanded row by row (m013 is the minor of rows 0..2 on columns 0,
// 1, 3), written out so that the compiler can schedule them freely; generated, every term a product of 5
// entries and every sum at most 6 deep, whence the error bounds below.
template <typename T>
std::array<T, 6> cofactors(const std::array<std::array<T, 6>, 5>& e) {
  const T m01 = -e[1][0] * e[0][1] + e[1][1] * e[0][0];
  const T m02 = -e[1][0] * e[0][2] + e[1][2] * e[0][0];
  const T m03 = -e[1][0] * e[0][3] + e[1][3] * e[0][0];
  const T m04 = -e[1][0] * e[0][4] + e[1][4] * e[0][0];
  const T m05 = -e[1][0] * e[0][5] + e[1][5] * e[0][0];
  const T m12 = -e[1][1] * e[0][2] + e[1][2] * e[0][1];
  const T m13 = -e[1][1] * e[0][3] + e[1][3] * e[0][1];
  const T m14 = -e[1][1] * e[0][4] + e[1][4] * e[0][1];
  const T m15 = -e[1][1] * e[0][5] + e[1][5] * e[0][1];
  const T m23 = -e[1][2] * e[0][3] + e[1][3] * e[0][2];
  const T m24 = -e[1][2] * e[0][4] + e[1][4] * e[0][2];
  const T m25 = -e[1][2] * e[0][5] + e[1][5] * e[0][2];
  const T m34 = -e[1][3] * e[0][4] + e[1][4] * e[0][3];
  const T m35 = -e[1][3] * e[0][5] + e[1][5] * e[0][3];
  const T m45 = -e[1][4] * e[0][5] + e[1][5] * e[0][4];
  const T m012 = e[2][0] * m12 - e[2][1] * m02 + e[2][2] * m01;
  const T m013 = e[2][0] * m13 - e[2][1] * m03 + e[2][3] * m01;
  const T m014 = e[2][0] * m14 - e[2][1] * m04 + e[2][4] * m01;
  const T m015 = e[2][0] * m15 - e[2][1] * m05 + e[2][5] * m01;
  const T m023 = e[2][0] * m23 - e[2][2] * m03 + e[2][3] * m02;
  const T m024 = e[2][0] * m24 - e[2][2] * m04 + e[2][4] * m02;
  const T m025 = e[2][0] * m25 - e[2][2] * m05 + e[2][5] * m02;
  const T m034 = e[2][0] * m34 - e[2][3] * m04 + e[2][4] * m03;
  const T m035 = e[2][0] * m35 - e[2][3] * m05 + e[2][5] * m03;
  const T m045 = e[2][0] * m45 - e[2][4] * m05 + e[2][5] * m04;
  const T m123 = e[2][1] * m23 - e[2][2] * m13 + e[2][3] * m12;
  const T m124 = e[2][1] * m24 - e[2][2] * m14 + e[2][4] * m12;
  const T m125 = e[2][1] * m25 - e[2][2] * m15 + e[2][5] * m12;
  const T m134 = e[2][1] * m34 - e[2][3] * m14 + e[2][4] * m13;
  const T m135 = e[2][1] * m35 - e[2][3] * m15 + e[2][5] * m13;
  const T m145 = e[2][1] * m45 - e[2][4] * m15 + e[2][5] * m14;
  const T m234 = e[2][2] * m34 - e[2][3] * m24 + e[2][4] * m23;
  const T m235 = e[2][2] * m35 - e[2][3] * m25 + e[2][5] * m23;
  const T m245 = e[2][2] * m45 - e[2][4] * m25 + e[2][5] * m24;
  const T m345 = e[2][3] * m45 - e[2][4] * m35 + e[2][5] * m34;
  const T m0123 = -e[3][0] * m123 + e[3][1] * m023 - e[3][2] * m013 + e[3][3] * m012;
  const T m0124 = -e[3][0] * m124 + e[3][1] * m024 - e[3][2] * m014 + e[3][4] * m012;
  const T m0125 = -e[3][0] * m125 + e[3][1] * m025 - e[3][2] * m015 + e[3][5] * m012;
  const T m0134 = -e[3][0] * m134 + e[3][1] * m034 - e[3][3] * m014 + e[3][4] * m013;
  const T m0135 = -e[3][0] * m135 + e[3][1] * m035 - e[3][3] * m015 + e[3][5] * m013;
  const T m0145 = -e[3][0] * m145 + e[3][1] * m045 - e[3][4] * m015 + e[3][5] * m014;
  const T m0234 = -e[3][0] * m234 + e[3][2] * m034 - e[3][3] * m024 + e[3][4] * m023;
  const T m0235 = -e[3][0] * m235 + e[3][2] * m035 - e[3][3] * m025 + e[3][5] * m023;
  const T m0245 = -e[3][0] * m245 + e[3][2] * m045 - e[3][4] * m025 + e[3][5] * m024;
  const T m0345 = -e[3][0] * m345 + e[3][3] * m045 - e[3][4] * m035 + e[3][5] * m034;
  const T m1234 = -e[3][1] * m234 + e[3][2] * m134 - e[3][3] * m124 + e[3][4] * m123;
  const T m1235 = -e[3][1] * m235 + e[3][2] * m135 - e[3][3] * m125 + e[3][5] * m123;
  const T m1245 = -e[3][1] * m245 + e[3][2] * m145 - e[3][4] * m125 + e[3][5] * m124;
  const T m1345 = -e[3][1] * m345 + e[3][3] * m145 - e[3][4] * m135 + e[3][5] * m134;
  const T m2345 = -e[3][2] * m345 + e[3][3] * m245 - e[3][4] * m235 + e[3][5] * m234;
  const T m01234 = e[4][0] * m1234 - e[4][1] * m0234 + e[4][2] * m0134 - e[4][3] * m0124 + e[4][4] * m0123;
  const T m01235 = e[4][0] * m1235 - e[4][1] * m0235 + e[4][2] * m0135 - e[4][3] * m0125 + e[4][5] * m0123;
  const T m01245 = e[4][0] * m1245 - e[4][1] * m0245 + e[4][2] * m0145 - e[4][4] * m0125 + e[4][5] * m0124;
  const T m01345 = e[4][0] * m1345 - e[4][1] * m0345 + e[4][3] * m0145 - e[4][4] * m0135 + e[4][5] * m0134;
  const T m02345 = e[4][0] * m2345 - e[4][2] * m0345 + e[4][3] * m0245 - e[4][4] * m0235 + e[4][5] * m0234;
  const T m12345 = e[4][1] * m2345 - e[4][2] * m1345 + e[4][3] * m1245 - e[4][4] * m1235 + e[4][5] * m1234;
  return {-m12345, m02345, -m01345, m01245, -m01235, m01234};
}

template <typename T>
std::array<std::array<T, 6>, 5> edges(const std::array<const Point6*, 6>& f) {
  std::array<std::array<T, 6>, 5> e;
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 6; ++k) e[i][k] = T((*f[i + 1])[k]) - T((*f[0])[k]);
  return e;
}

template <typename T>
T row_norm_product(const std::array<std::array<T, 6>, 5>& e) {
  T product = 1;
  for (const auto& row : e) {
    T n = 0;
    for (const T& x : row) n += std::abs(x);
    product *= n;
  }
  return product;
}

}  // namespace

FilteredHyperplane facet_hyperplane(const std::array<const Point6*, 6>& facet) {
  const auto e = edges<double>(facet);
  const auto c = cofactors(e);
  FilteredHyperplane h;
  for (int k = 0; k < 6; ++k) h.normal[k] = c[k];
  h.magnitude = row_norm_product(e);
  return h;
}

int orientation(const std::array<const Point6*, 6>& facet, const FilteredHyperplane& plane, const Point6& p,
                bool exact) {
  if (const int s = filtered_orientation(plane, *facet[0], p); s != 0 || !exact) return s;
  {
    const auto e = edges<long double>(facet);
    if (const int s = filtered_sign(cofactors(e), row_norm_product(e), *facet[0], p)) return s;
  }
  const auto e = edges<CGAL::Mpzf>(facet);
  const auto c = cofactors(e);
  CGAL::Mpzf sum(0);
  for (int k = 0; k < 6; ++k) sum = sum + c[k] * (CGAL::Mpzf(p[k]) - CGAL::Mpzf((*facet[0])[k]));
  return sum.sign();
}

}  // namespace graspkit::geometry::detail
