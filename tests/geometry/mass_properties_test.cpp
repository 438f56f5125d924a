// Mass properties against closed forms and an independent tetrahedral computation in long double.
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/io/mesh_reader.h>

#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <cmath>

namespace graspkit::testing {
namespace {

using Eigen::Matrix3d;
using geometry::mass_properties;
using geometry::principal_frame;

constexpr double kPi = 3.14159265358979323846;

double relative_error(const Matrix3d& a, const Matrix3d& b) { return (a - b).norm() / b.norm(); }

// Reference: tetrahedra from an apex of our choosing, each integrated by the canonical formula
// C = V/20 (Σ v_i v_iᵀ + (Σ v_i)(Σ v_i)ᵀ) over its four vertices, summed in long double.
geometry::MassProperties tetrahedral_reference(const TriangleMesh& mesh, const Vec3& apex) {
  using Vec = Eigen::Matrix<long double, 3, 1>;
  using Mat = Eigen::Matrix<long double, 3, 3>;
  long double volume = 0;
  Vec first = Vec::Zero();
  Mat second = Mat::Zero();
  const Vec o = apex.cast<long double>();
  for (const auto& t : mesh.triangles) {
    const Vec p[4] = {o, mesh.vertices[t[0]].cast<long double>(), mesh.vertices[t[1]].cast<long double>(),
                      mesh.vertices[t[2]].cast<long double>()};
    const long double v = (p[1] - o).dot((p[2] - o).cross(p[3] - o)) / 6;
    Vec sum = Vec::Zero();
    Mat outer = Mat::Zero();
    for (const Vec& q : p) {
      sum += q;
      outer += q * q.transpose();
    }
    volume += v;
    first += v * sum / 4;
    second += v / 20 * (outer + sum * sum.transpose());
  }
  const Vec com = first / volume;
  const Mat c = second - volume * com * com.transpose();
  geometry::MassProperties out;
  out.volume = double(volume);
  out.center_of_mass = com.cast<double>();
  out.inertia = (c.trace() * Mat::Identity() - c).cast<double>();
  return out;
}

TEST(MassProperties, UnitCube) {
  const auto mp = mass_properties(unit_cube());
  EXPECT_DOUBLE_EQ(mp.volume, 1.0);
  EXPECT_NEAR((mp.center_of_mass - Vec3(0.5, 0.5, 0.5)).norm(), 0.0, 1e-15);
  EXPECT_LT(relative_error(mp.inertia, Matrix3d::Identity() / 6.0), 1e-14);
}

TEST(MassProperties, BoxClosedForm) {
  const double a = 0.3, b = 0.05, c = 1.7, v = a * b * c;
  const auto mp = mass_properties(box(a, b, c));
  EXPECT_NEAR(mp.volume, v, 1e-15 * v);
  EXPECT_NEAR((mp.center_of_mass - Vec3(a, b, c) / 2).norm(), 0.0, 1e-15);
  const Matrix3d expected =
      Eigen::Vector3d(b * b + c * c, a * a + c * c, a * a + b * b).asDiagonal() * (v / 12);
  EXPECT_LT(relative_error(mp.inertia, expected), 1e-14);
}

TEST(MassProperties, TessellatedCylinderClosedForm) {
  // A prism on a regular n-gon of circumradius r: area A = n r² sin(2π/n) / 2 and polar moment
  // J = n r⁴ sin(2π/n) (2 + cos(2π/n)) / 12.
  const double r = 0.04, h = 0.15;
  const int n = 37;
  const double area = n * r * r * std::sin(2 * kPi / n) / 2;
  const double polar = n * std::pow(r, 4) * std::sin(2 * kPi / n) * (2 + std::cos(2 * kPi / n)) / 12;
  const auto mp = mass_properties(cylinder(r, h, n));
  EXPECT_NEAR(mp.volume, area * h, 1e-14 * area * h);
  EXPECT_NEAR((mp.center_of_mass - Vec3(0, 0, h / 2)).norm(), 0.0, 1e-15);
  const double side = polar * h / 2 + area * h * h * h / 12;
  const Matrix3d expected = Eigen::Vector3d(side, side, polar * h).asDiagonal();
  EXPECT_LT(relative_error(mp.inertia, expected), 1e-13);
}

TEST(MassProperties, TessellatedSphereVolumeClosedFormAndInertiaIndependent) {
  // Every latitude band of a UV sphere is a frustum of a regular n-gonal pyramid (its quads are planar
  // trapezoids), the caps are pyramids: V = Σ h/3 (A₁ + A₂ + √(A₁A₂)).
  const double r = 0.05;
  const int rings = 24, n = 48;
  const TriangleMesh sphere = uv_sphere(r, rings, n);
  auto polygon_area = [&](double radius) { return n * radius * radius * std::sin(2 * kPi / n) / 2; };
  double volume = 0;
  for (int i = 0; i < rings; ++i) {
    const double z0 = -r * std::cos(kPi * i / rings), z1 = -r * std::cos(kPi * (i + 1) / rings);
    const double a0 = polygon_area(r * std::sin(kPi * i / rings)),
                 a1 = polygon_area(r * std::sin(kPi * (i + 1) / rings));
    volume += (z1 - z0) / 3 * (a0 + a1 + std::sqrt(a0 * a1));
  }
  const auto mp = mass_properties(sphere);
  EXPECT_NEAR(mp.volume, volume, 1e-13 * volume);
  const auto ref = tetrahedral_reference(sphere, Vec3(0, 0, r));
  EXPECT_NEAR(mp.volume, ref.volume, 1e-14 * ref.volume);
  EXPECT_LT((mp.center_of_mass - ref.center_of_mass).norm(), 1e-14 * r);
  EXPECT_LT(relative_error(mp.inertia, ref.inertia), 1e-13);
  EXPECT_LT(mp.volume, 4.0 / 3.0 * kPi * r * r * r);  // inscribed in the smooth sphere
}

TEST(MassProperties, FarFromOriginKeepsPrecision) {
  // A 5 cm object 1 km away: integrating about the origin would lose ~1e-3 of the inertia.
  const TriangleMesh near = uv_sphere(0.05, 16, 32);
  const Vec3 offset(1000.0, -1000.0, 1000.0);
  const auto at_origin = mass_properties(near);
  const auto far = mass_properties(translated(near, offset));
  EXPECT_NEAR(far.volume, at_origin.volume, 1e-12 * at_origin.volume);
  EXPECT_LT((far.center_of_mass - offset - at_origin.center_of_mass).norm(), 1e-12 * 0.1);
  EXPECT_LT(relative_error(far.inertia, at_origin.inertia), 1e-11);
}

TEST(MassProperties, AgreesWithIndependentComputationOnScan) {
  const auto bowl = io::read_mesh(data_path("tri_evo_bowl.obj")).mesh;
  const auto mp = mass_properties(bowl);
  const auto ref = tetrahedral_reference(bowl, bowl.vertices[0]);
  EXPECT_NEAR(mp.volume, ref.volume, 1e-12 * ref.volume);
  EXPECT_LT((mp.center_of_mass - ref.center_of_mass).norm(), 1e-12 * 0.2);
  EXPECT_LT(relative_error(mp.inertia, ref.inertia), 1e-11);
}

TEST(MassProperties, InvertedMeshNegatesVolumeAndInertia) {
  const auto mp = mass_properties(inverted(box(1, 2, 3)));
  EXPECT_DOUBLE_EQ(mp.volume, -6.0);
  EXPECT_NEAR((mp.center_of_mass - Vec3(0.5, 1, 1.5)).norm(), 0, 1e-14);
  EXPECT_LT(mp.inertia(0, 0), 0);
}

TEST(MassProperties, EmptyMeshIsZero) {
  const auto mp = mass_properties(TriangleMesh{});
  EXPECT_EQ(mp.volume, 0.0);
}

// ------------------------------------------------------------------------------------------ principal frame
// ----

void expect_right_handed_orthonormal(const Matrix3d& axes) {
  EXPECT_LT((axes.transpose() * axes - Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(axes.determinant(), 1.0, 1e-12);
}

TEST(PrincipalFrame, RotatedBoxAxesFollowTheRotationInAscendingOrder) {
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()) * Eigen::AngleAxisd(0.3, Vec3::UnitX()))
          .toRotationMatrix();
  TriangleMesh b = translated(box(1, 2, 3), Vec3(-0.5, -1, -1.5));
  for (Vec3& v : b.vertices) v = rotation * v;
  const auto frame = principal_frame(mass_properties(b).inertia);
  EXPECT_LT(frame.moments[0], frame.moments[1]);
  EXPECT_LT(frame.moments[1], frame.moments[2]);
  // Smallest moment about the longest side (z), largest about the shortest (x).
  EXPECT_NEAR(std::abs(frame.axes.col(0).dot(rotation.col(2))), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(frame.axes.col(1).dot(rotation.col(1))), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(frame.axes.col(2).dot(rotation.col(0))), 1.0, 1e-12);
  expect_right_handed_orthonormal(frame.axes);
  for (int i = 0; i < 2; ++i) {
    Eigen::Index k;
    frame.axes.col(i).cwiseAbs().maxCoeff(&k);
    EXPECT_GT(frame.axes(k, i), 0) << "sign rule, axis " << i;
  }
}

TEST(PrincipalFrame, SignsDoNotDependOnTheEigensolversChoice) {
  const Matrix3d inertia = Eigen::Vector3d(1, 2, 3).asDiagonal();
  const auto a = principal_frame(inertia);
  const auto b = principal_frame(-(-inertia));
  EXPECT_EQ(a.axes, b.axes);
  EXPECT_EQ(a.axes, Matrix3d::Identity());
}

TEST(PrincipalFrame, CubeTiesGiveTheWorldFrame) {
  const auto frame = principal_frame(mass_properties(unit_cube()).inertia);
  EXPECT_EQ(frame.axes, Matrix3d::Identity());
  EXPECT_NEAR(frame.moments[0], 1.0 / 6, 1e-15);
}

TEST(PrincipalFrame, CylinderTieBrokenByTheWorldAxes) {
  // A long prism: z is the distinct (smallest) moment; the tied pair takes world x then y.
  const auto frame = principal_frame(mass_properties(cylinder(0.02, 0.3, 64)).inertia);
  EXPECT_LT((frame.axes.col(0) - Vec3::UnitZ()).norm(), 1e-12);
  EXPECT_LT((frame.axes.col(1) - Vec3::UnitX()).norm(), 1e-12);
  EXPECT_LT((frame.axes.col(2) - Vec3::UnitY()).norm(), 1e-12);
  // A flat disc: z is the distinct (largest) moment, the tied pair first.
  const auto disc = principal_frame(mass_properties(cylinder(0.1, 0.01, 64)).inertia);
  EXPECT_LT((disc.axes.col(2) - Vec3::UnitZ()).norm(), 1e-12);
  expect_right_handed_orthonormal(disc.axes);
}

}  // namespace
}  // namespace graspkit::testing
