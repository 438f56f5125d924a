#include "mass_properties.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace graspkit::geometry {
namespace {

// Accumulators of one block: 6×signed volume, its first moments, and the 6 distinct second-moment terms.
struct Sums {
  double v6 = 0, mx = 0, my = 0, mz = 0, xx = 0, yy = 0, zz = 0, xy = 0, yz = 0, zx = 0;
  void add(const Sums& o) {
    v6 += o.v6;
    mx += o.mx;
    my += o.my;
    mz += o.mz;
    xx += o.xx;
    yy += o.yy;
    zz += o.zz;
    xy += o.xy;
    yz += o.yz;
    zx += o.zx;
  }
};

// For the tetrahedron (r, a, b, c) with d = a·(b×c) = 6 V and s = a+b+c (all relative to r):
//   ∫x dV = d s_x / 24,  ∫x_p x_q dV = d (a_p a_q + b_p b_q + c_p c_q + s_p s_q) / 120.
Sums integrate_block(const Vec3* v, const Triangle* t, const Triangle* end, const Vec3& r) {
  Sums s;
  for (; t != end; ++t) {
    const Vec3 a = v[(*t)[0]] - r, b = v[(*t)[1]] - r, c = v[(*t)[2]] - r;
    const double d = a.dot(b.cross(c));
    const Vec3 m = a + b + c;
    s.v6 += d;
    s.mx += d * m.x();
    s.my += d * m.y();
    s.mz += d * m.z();
    s.xx += d * (a.x() * a.x() + b.x() * b.x() + c.x() * c.x() + m.x() * m.x());
    s.yy += d * (a.y() * a.y() + b.y() * b.y() + c.y() * c.y() + m.y() * m.y());
    s.zz += d * (a.z() * a.z() + b.z() * b.z() + c.z() * c.z() + m.z() * m.z());
    s.xy += d * (a.x() * a.y() + b.x() * b.y() + c.x() * c.y() + m.x() * m.y());
    s.yz += d * (a.y() * a.z() + b.y() * b.z() + c.y() * c.z() + m.y() * m.z());
    s.zx += d * (a.z() * a.x() + b.z() * b.x() + c.z() * c.x() + m.z() * m.x());
  }
  return s;
}

// Sign rule of principal_frame: the component of largest magnitude is positive.
Vec3 canonical_sign(const Vec3& axis) {
  Eigen::Index k = 0;
  axis.cwiseAbs().maxCoeff(&k);
  return axis[k] < 0 ? Vec3(-axis) : axis;
}

// The world axis with the longest projection onto the plane normal to `normal`, projected and normalised.
Vec3 world_axis_in_plane(const Vec3& normal) {
  Vec3 best = Vec3::Zero();
  for (int k = 0; k < 3; ++k) {
    const Vec3 p = Vec3::Unit(k) - normal[k] * normal;
    if (p.norm() > best.norm() * (1 + 1e-12)) best = p;
  }
  return best.normalized();
}

}  // namespace

MassProperties mass_properties(const TriangleMesh& mesh) {
  MassProperties out;
  if (mesh.triangles.empty()) return out;
  // Any point near the mesh serves as the reference; a vertex costs nothing to find.
  const Vec3 r = mesh.vertices[mesh.triangles.front()[0]];
  constexpr std::size_t kBlock = 1024;
  Sums total;
  const Triangle* t = mesh.triangles.data();
  const Triangle* end = t + mesh.triangles.size();
  while (t != end) {
    const Triangle* block_end = t + std::min<std::size_t>(kBlock, end - t);
    total.add(integrate_block(mesh.vertices.data(), t, block_end, r));
    t = block_end;
  }
  out.volume = total.v6 / 6.0;
  if (out.volume == 0.0) return out;
  const Vec3 offset = Vec3(total.mx, total.my, total.mz) / (24.0 * out.volume);
  out.center_of_mass = r + offset;
  // Second moments about r, then shifted to the centre of mass (parallel-axis theorem).
  Eigen::Matrix3d second;
  second << total.xx, total.xy, total.zx,  //
      total.xy, total.yy, total.yz,        //
      total.zx, total.yz, total.zz;
  second = second / 120.0 - out.volume * offset * offset.transpose();
  out.inertia = second.trace() * Eigen::Matrix3d::Identity() - second;
  return out;
}

PrincipalFrame principal_frame(const Eigen::Matrix3d& inertia) {
  const Eigen::Matrix3d symmetric = 0.5 * (inertia + inertia.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(symmetric);
  PrincipalFrame frame;
  frame.moments = solver.eigenvalues();  // ascending
  const Eigen::Matrix3d& v = solver.eigenvectors();
  const double tol = 1e-9 * frame.moments.cwiseAbs().maxCoeff();
  const bool low_tie = frame.moments[1] - frame.moments[0] <= tol;
  const bool high_tie = frame.moments[2] - frame.moments[1] <= tol;
  Vec3 a0, a1;
  if (low_tie && high_tie) {
    frame.axes.setIdentity();
    return frame;
  } else if (low_tie) {  // axis 2 is the only distinct one
    const Vec3 a2 = canonical_sign(v.col(2));
    a0 = world_axis_in_plane(a2);
    a1 = a2.cross(a0);
  } else if (high_tie) {  // axis 0 is the only distinct one
    a0 = canonical_sign(v.col(0));
    a1 = world_axis_in_plane(a0);
  } else {
    a0 = canonical_sign(v.col(0));
    a1 = canonical_sign(v.col(1));
  }
  frame.axes.col(0) = a0;
  frame.axes.col(1) = a1;
  frame.axes.col(2) = a0.cross(a1);
  return frame;
}

}  // namespace graspkit::geometry
