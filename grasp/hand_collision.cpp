#include "hand_collision.h"

#include <limits>

namespace graspkit::grasp {

double CollisionWorld::object_gap(const Sphere& s, int& hint) const {
  const geometry::ClosestPoint p = object->closest(s.center, hint);
  hint = p.triangle;
  return p.distance - s.radius;
}

double CollisionWorld::obstacle_gap(const Sphere& s) const {
  double gap = std::numeric_limits<double>::infinity();
  for (const geometry::SurfaceQueries* mesh : obstacles.meshes)
    gap = std::min(gap, mesh->closest(s.center).distance - s.radius);
  for (const Sphere& o : obstacles.spheres) gap = std::min(gap, (s.center - o.center).norm() - s.radius - o.radius);
  return gap;
}

bool CollisionWorld::inside_obstacle(const Vec3& p) const {
  for (const geometry::SurfaceQueries* mesh : obstacles.meshes)
    if (mesh->contains(p)) return true;
  return false;
}

bool CollisionWorld::admits(const Sphere& s) const {
  if (object->intersects_ball(s.center, s.radius - object_tolerance)) return false;
  for (const geometry::SurfaceQueries* mesh : obstacles.meshes)
    if (mesh->intersects_ball(s.center, s.radius - obstacle_tolerance)) return false;
  for (const Sphere& o : obstacles.spheres)
    if ((s.center - o.center).norm() < s.radius + o.radius - obstacle_tolerance) return false;
  return true;
}

}  // namespace graspkit::grasp
