#include "hand_collision.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspkit::grasp {

double CollisionWorld::object_gap(const Sphere& s, int& hint) const {
  // Within a quarter of the clearance: the advancement steps a little shorter, its queries stop after a few
  // boxes.
  return object->clearance_bound(s.center, s.radius, 0.25, hint);
}

namespace {

// Calls visit(sphere) for each obstacle sphere under the tree nodes whose spheres pass `near`, and for each
// sphere the tree does not hold; stops when visit returns false. The nearer child goes first, so that a visit
// that tightens `near` (the least gap so far) prunes more.
template <class Near, class Visit>
bool each_sphere(const Obstacles& o, const Vec3& from, Near near, Visit visit) {
  int stack[64];
  int top = 0;
  if (!o.tree.empty()) stack[top++] = 0;
  while (top > 0) {
    const SphereNode& node = o.tree[stack[--top]];
    if (!near(node.sphere)) continue;
    if (node.leaf()) {
      if (!visit(node.sphere)) return false;
      continue;
    }
    const Sphere& a = o.tree[node.children[0]].sphere;
    const Sphere& b = o.tree[node.children[1]].sphere;
    const bool a_first = (a.center - from).squaredNorm() - a.radius * a.radius <=
                         (b.center - from).squaredNorm() - b.radius * b.radius;
    stack[top++] = a_first ? node.children[1] : node.children[0];
    stack[top++] = a_first ? node.children[0] : node.children[1];
  }
  for (std::size_t k = o.tree_spheres; k < o.spheres.size(); ++k)
    if (!visit(o.spheres[k])) return false;
  return true;
}

}  // namespace

void Obstacles::add_spheres(const std::vector<Sphere>& more) {
  spheres.insert(spheres.end(), more.begin(), more.end());
  tree = sphere_tree(spheres);
  tree_spheres = spheres.size();
}

double CollisionWorld::obstacle_gap(const Sphere& s, double enough) const {
  // Like the object's: within a quarter, so that far meshes and far runs of spheres cost a few box and sphere
  // tests.
  constexpr double kSlack = 0.25;
  double least = std::numeric_limits<double>::infinity();
  for (const geometry::SurfaceQueries* mesh : obstacles.meshes) {
    int hint = -1;
    least = std::min(least, mesh->clearance_bound(s.center, s.radius, kSlack, hint, enough));
  }
  bool loose = false;   // a node was left because its bound kept it within the slack of the least gap
  bool beyond = false;  // a node was left because its bound is at least `enough`
  each_sphere(
      obstacles, s.center,
      [&](const Sphere& bound) {
        const double g = gap(s, bound);
        if (g >= least) return false;
        if (g >= enough) {
          beyond = true;
          return false;
        }
        if (least > 0 && g >= (1 - kSlack) * least) {
          loose = true;
          return false;
        }
        return true;
      },
      [&](const Sphere& o) {
        least = std::min(least, gap(s, o));
        return true;
      });
  const double bound = loose && least > 0 ? (1 - kSlack) * least : least;
  return beyond ? std::min(bound, enough) : bound;
}

bool CollisionWorld::inside_obstacle(const Vec3& p) const {
  for (const geometry::SurfaceQueries* mesh : obstacles.meshes)
    if (mesh->contains(p)) return true;
  return false;
}

namespace {

// How far the sphere moves along `unit` before it touches one of the obstacles' spheres (max_t if none).
double spheres_sweep(const Obstacles& obstacles, const Sphere& s, const Vec3& unit, double max_t) {
  double t = max_t;
  each_sphere(
      obstacles, s.center,
      [&](const Sphere& bound) {
        return geometry::ray_ball_entry(s.center, unit, bound.center, s.radius + bound.radius, t) <= t;
      },
      [&](const Sphere& o) {
        t = std::min(t, geometry::ray_ball_entry(s.center, unit, o.center, s.radius + o.radius, t));
        return true;
      });
  return t;
}

}  // namespace

double CollisionWorld::obstacle_sweep(const Sphere& s, const Vec3& unit, double max_t) const {
  double t = max_t;
  for (const geometry::SurfaceQueries* mesh : obstacles.meshes)
    t = std::min(t, mesh->sphere_cast(s.center, s.radius, unit, t).value_or(t));
  return spheres_sweep(obstacles, s, unit, t);
}

CollisionWorld::TreeSweep CollisionWorld::sweep_tree(const std::vector<SphereNode>& tree, const Pose& pose,
                                                     const Vec3& unit, double max_t) const {
  TreeSweep out;
  if (tree.empty()) return out;
  if (const auto hit = object->tree_cast(tree, pose, unit, max_t))
    out.object = hit->second, out.leaf = hit->first;
  // The obstacles matter only before the object.
  double limit = std::min(max_t, out.object);
  for (const geometry::SurfaceQueries* mesh : obstacles.meshes)
    if (const auto hit = mesh->tree_cast(tree, pose, unit, limit))
      if (hit->second < out.obstacle) out.obstacle = limit = hit->second;
  if (obstacles.spheres.empty()) return out;
  // Down the tree, past nodes whose sphere stays clear of the obstacle spheres for longer than the earliest
  // touch so far.
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const SphereNode& node = tree[stack.back()];
    stack.pop_back();
    const double t = spheres_sweep(obstacles, {pose * node.sphere.center, node.sphere.radius}, unit, limit);
    if (!(t < limit)) continue;
    if (node.leaf()) {
      out.obstacle = limit = t;
      continue;
    }
    stack.insert(stack.end(), {node.children[0], node.children[1]});
  }
  return out;
}

bool CollisionWorld::admits_tree(const std::vector<SphereNode>& tree, const Pose& pose) const {
  std::vector<int> stack;
  if (!tree.empty()) stack.push_back(0);
  while (!stack.empty()) {
    const SphereNode& node = tree[stack.back()];
    stack.pop_back();
    // A node whose sphere is admitted holds only admitted leaves: each test shrinks the sphere by a
    // tolerance.
    if (admits({pose * node.sphere.center, node.sphere.radius})) continue;
    if (node.leaf()) return false;
    stack.insert(stack.end(), {node.children[0], node.children[1]});
  }
  return true;
}

bool CollisionWorld::admits(const Sphere& s, bool meshes) const {
  if (object->intersects_ball(s.center, s.radius - object_tolerance)) return false;
  if (meshes)
    for (const geometry::SurfaceQueries* mesh : obstacles.meshes)
      if (mesh->intersects_ball(s.center, s.radius - obstacle_tolerance)) return false;
  const auto overlaps = [&](const Sphere& o) {
    return (s.center - o.center).norm() < s.radius + o.radius - obstacle_tolerance;
  };
  return each_sphere(obstacles, s.center, overlaps, [&](const Sphere& o) { return !overlaps(o); });
}

}  // namespace graspkit::grasp
