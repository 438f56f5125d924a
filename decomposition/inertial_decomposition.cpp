#include "inertial_decomposition.h"

#include "../common/error.h"

namespace graspkit::decomposition {

Component whole_object(geometry::TriangleMesh mesh) {
  Component c;
  c.mass = geometry::mass_properties(mesh);
  if (!(c.mass.volume > 0))
    throw Error("the object encloses no positive volume: it must be a closed, outward solid");
  c.frame = geometry::principal_frame(c.mass.inertia);
  c.source_triangle.resize(mesh.triangles.size());
  for (std::size_t i = 0; i < c.source_triangle.size(); ++i) c.source_triangle[i] = std::int32_t(i);
  c.mesh = std::move(mesh);
  return c;
}

geometry::Plane inertial_cut_plane(const Component& component, int axis) {
  if (axis < 0 || axis > 2) throw Error("principal axis must be 0, 1 or 2");
  return {component.mass.center_of_mass, component.frame.axes.col(axis)};
}

std::pair<Component, Component> cut_in_two(const Component& component, int axis) {
  const geometry::Plane plane = inertial_cut_plane(component, axis);
  geometry::SplitResult cut = geometry::split(component.mesh, plane);
  auto child = [&](geometry::SplitSide& side, const char* suffix, double side_sign) {
    Component c;
    c.path = component.path + suffix;
    c.region = component.region;
    c.region.push_back({plane.point, side_sign * plane.normal});
    c.source_triangle.reserve(side.source_triangle.size());
    for (std::int32_t s : side.source_triangle)
      c.source_triangle.push_back(s < 0 ? -1 : component.source_triangle[s]);
    c.mesh = std::move(side.mesh);
    if (!c.mesh.empty()) {
      c.mass = geometry::mass_properties(c.mesh);
      c.frame = geometry::principal_frame(c.mass.inertia);
    }
    return c;
  };
  return {child(cut.below, ".0", 1.0), child(cut.above, ".1", -1.0)};
}

std::vector<const Component*> Decomposition::leaves() const {
  std::vector<const Component*> out;
  for (const Component& c : nodes)
    if (c.children[0] < 0) out.push_back(&c);
  return out;
}

Decomposition decompose(const geometry::TriangleMesh& mesh, const DecompositionOptions& options) {
  Decomposition tree;
  tree.nodes.push_back(whole_object(mesh));
  const std::size_t planned = (std::size_t(1) << std::min(options.depth, 30)) - 1;
  std::size_t cuts = 0;
  std::vector<int> level = {0};
  for (int depth = 0; depth < options.depth; ++depth) {
    const int axis = options.axis_order[depth % 3];
    std::vector<int> next;
    for (int index : level) {
      auto [below, above] = cut_in_two(tree.nodes[index], axis);
      if (below.mesh.empty() || above.mesh.empty()) continue;  // the plane did not separate: stays a leaf
      for (Component* c : {&below, &above}) {
        c->parent = index;
        next.push_back(int(tree.nodes.size()));
        tree.nodes.push_back(std::move(*c));
      }
      tree.nodes[index].children = {next[next.size() - 2], next.back()};
      if (options.progress && !options.progress(++cuts, planned)) return tree;
    }
    level = std::move(next);
  }
  return tree;
}

}  // namespace graspkit::decomposition
