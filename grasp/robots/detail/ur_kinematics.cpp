#include "ur_kinematics.h"

#include <cmath>

namespace graspkit::grasp::detail {
namespace {

// For frames T_i = RotZ(θi) TransZ(di) TransX(ai) RotX(αi):
// - joints 2, 3 and 4 turn about one horizontal axis z1 = (sin θ1, −cos θ1, 0), and every origin after the
//   shoulder lies in the arm's plane but for d4 along z1, so the wrist centre p5 = p6 − d6 z6 satisfies
//   p5x sin θ1 − p5y cos θ1 = d4;
// - the last axes make z6 · z1 = cos θ5, and z1 · x6 = cos θ6 sin θ5, z1 · y6 = −sin θ6 sin θ5;
// - what is left, joints 2 to 4, is a planar three-link arm reaching origin 3 in frame 1.
double wrap(double angle) {
  angle = std::remainder(angle, 2 * M_PI);
  return angle <= -M_PI ? angle + 2 * M_PI : angle;
}

Pose dh(double theta, double d, double a, double alpha) {
  Pose t = Pose::Identity();
  t.linear() =
      (Eigen::AngleAxisd(theta, Vec3::UnitZ()) * Eigen::AngleAxisd(alpha, Vec3::UnitX())).toRotationMatrix();
  t.translation() = Vec3(a * std::cos(theta), a * std::sin(theta), d);
  return t;
}

}  // namespace

std::vector<std::array<double, 6>> ur_inverse(const UrGeometry& ur, const Pose& flange,
                                              double theta6_if_free) {
  std::vector<std::array<double, 6>> out;
  const Vec3 p = flange.translation();
  const Vec3 x6 = flange.linear().col(0), y6 = flange.linear().col(1), z6 = flange.linear().col(2);
  const Vec3 p5 = p - ur.d6 * z6;
  const double rho = std::hypot(p5.x(), p5.y());
  if (rho < std::abs(ur.d4) || rho == 0)
    return out;  // the wrist centre inside the shoulder's offset cylinder
  const double phi = std::atan2(p5.y(), p5.x()), offset = std::asin(std::clamp(ur.d4 / rho, -1.0, 1.0));
  for (const double theta1 : {phi + offset, phi + M_PI - offset}) {
    const Vec3 z1(std::sin(theta1), -std::cos(theta1), 0);
    const double c5 = std::clamp(z6.dot(z1), -1.0, 1.0);
    for (const double sign5 : {1.0, -1.0}) {
      const double theta5 = sign5 * std::acos(c5), s5 = std::sin(theta5);
      const double theta6 =
          std::abs(s5) < 1e-12 ? theta6_if_free : std::atan2(-z1.dot(y6) / s5, z1.dot(x6) / s5);
      // Frame 4 in frame 1: T14 = T01⁻¹ T06 T56⁻¹ T45⁻¹.
      const Pose t14 = dh(theta1, ur.d1, 0, M_PI / 2).inverse() * flange * dh(theta6, ur.d6, 0, 0).inverse() *
                       dh(theta5, ur.d5, 0, -M_PI / 2).inverse();
      const double x = t14.translation().x(),
                   y = t14.translation().y();  // origin 3: a2 (c2, s2) + a3 (c23, s23)
      const double c3 = (x * x + y * y - ur.a2 * ur.a2 - ur.a3 * ur.a3) / (2 * ur.a2 * ur.a3);
      if (std::abs(c3) > 1 + 1e-12) continue;  // out of the arm's reach in its plane
      for (const double sign3 : {1.0, -1.0}) {
        const double theta3 = sign3 * std::acos(std::clamp(c3, -1.0, 1.0));
        const double theta2 =
            std::atan2(y, x) - std::atan2(ur.a3 * std::sin(theta3), ur.a2 + ur.a3 * std::cos(theta3));
        const double theta234 = std::atan2(t14.linear()(1, 0), t14.linear()(0, 0));
        out.push_back({wrap(theta1), wrap(theta2), wrap(theta3), wrap(theta234 - theta2 - theta3),
                       wrap(theta5), wrap(theta6)});
        if (c3 >= 1 || c3 <= -1) break;  // the elbow straight: one solution, not two
      }
    }
  }
  return out;
}

}  // namespace graspkit::grasp::detail
