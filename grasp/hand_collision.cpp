#include "hand_collision.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspkit::grasp {

double CollisionWorld::object_gap(const Sphere& s, int& hint) const {
  // Within a quarter of the clearance: the advancement steps a little shorter, its queries stop after a few boxes.
  return object->clearance_bound(s.center, s.radius, 0.25, hint);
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

double CollisionWorld::obstacle_sweep(const Sphere& s, const Vec3& unit, double max_t) const {
  double t = max_t;
  for (const geometry::SurfaceQueries* mesh : obstacles.meshes)
    t = std::min(t, mesh->sphere_cast(s.center, s.radius, unit, t).value_or(t));
  for (const Sphere& o : obstacles.spheres)
    t = std::min(t, geometry::ray_ball_entry(s.center, unit, o.center, s.radius + o.radius, t));
  return t;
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
