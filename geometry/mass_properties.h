// Mass properties of a closed triangle mesh by exact volume integrals (Mirtich 1996, in Eberly's form),
// uniform density 1, and the principal inertial frame the planner samples grasps along (paper §III.A,
// Algorithm 1).
#pragma once

#include "triangle_mesh.h"

#include <Eigen/Core>

namespace graspkit::geometry {

/// Volume integrals of a closed mesh, density 1: multiply `inertia` by a density (kg/m^3) to get kg m^2.
/// For a mesh that is not closed the integrals are not defined (they depend on a reference point); callers
/// check `closed` first (see mesh_validity.h). An inward-oriented mesh gives a negative volume and a negated
/// inertia.
struct MassProperties {
  double volume = 0.0;                                // m^3
  Vec3 center_of_mass = Vec3::Zero();                 // m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the centre of mass, m^5 (times density)
};

/// Integrates about a vertex of the mesh rather than the origin: a mesh 1 km away keeps the precision it has
/// at the origin (coordinates near the reference subtract exactly). Partial sums are blocked so that rounding
/// grows with the number of blocks, not of triangles.
MassProperties mass_properties(const TriangleMesh& mesh);

/// Principal moments (ascending) and axes (column i is the axis of moment i) of an inertia tensor, forming a
/// right-handed frame with deterministic signs and order:
///   - the component of largest magnitude of axes 0 and 1 is positive (the first such on a tie);
///     axis 2 = axis 0 × axis 1;
///   - moments that agree within 1e-9 of the largest are equal, and the eigenspace they span has no preferred
///     directions of its own: its first axis is the world axis whose projection onto the eigenspace is
///     longest (projected and normalised; the lowest world index on a tie), the next completes the
///     right-handed frame. When all three agree (a cube, a sphere) the frame is the world frame.
struct PrincipalFrame {
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};
PrincipalFrame principal_frame(const Eigen::Matrix3d& inertia);

}  // namespace graspkit::geometry
