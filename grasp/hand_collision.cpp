#include "hand_collision.h"

#include <limits>

namespace graspkit::grasp {

double CollisionWorld::object_gap(const Sphere& s) const {
  return object->closest(s.center).distance - s.radius;
}

double CollisionWorld::obstacle_gap(const Sphere& s) const {
  double gap = std::numeric_limits<double>::infinity();
  for (const geometry::SurfaceQueries* mesh : obstacles.meshes) {
    const double d = mesh->closest(s.center).distance;
    // Environment meshes are few triangles: the inside test is cheap, and a link buried whole in a table is found.
    gap = std::min(gap, (mesh->contains(s.center) ? -d : d) - s.radius);
  }
  for (const Sphere& o : obstacles.spheres) gap = std::min(gap, (s.center - o.center).norm() - s.radius - o.radius);
  return gap;
}

bool CollisionWorld::admits(const Sphere& s) const {
  return object_gap(s) >= -object_tolerance && obstacle_gap(s) >= -obstacle_tolerance;
}

}  // namespace graspkit::grasp
