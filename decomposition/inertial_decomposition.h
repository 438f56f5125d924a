// The inertial-axes decomposition (IAD, paper Algorithm 2): cut a closed object through its centre of mass,
// normal to one of its principal axes, and recurse on the parts with their own axes. Each hand of an
// interactive grasp (Algorithm 3) then gets its own component.
#pragma once

#include "../geometry/mass_properties.h"
#include "../geometry/plane_split.h"
#include "../geometry/triangle_mesh.h"

#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace graspkit::decomposition {

/// A node of the decomposition tree. Paths name the cuts that made it: the whole object is "0", the part of
/// "0" below its cut plane is "0.0", the part above it "0.1", and so on.
struct Component {
  std::string path = "0";
  geometry::TriangleMesh mesh;
  geometry::MassProperties mass;
  geometry::PrincipalFrame frame;
  std::vector<std::int32_t> source_triangle;  // into the whole object's triangles; -1 for cap triangles
  /// The cuts that made it, as the half-spaces normal · (x − point) ≤ 0 whose intersection with the whole
  /// object it is (empty for the whole object).
  std::vector<geometry::Plane> region;
  int parent = -1;                         // index in Decomposition::nodes
  std::array<int, 2> children = {-1, -1};  // below, above; -1 for a leaf
};

/// The component of a whole mesh: its mass properties and axes.
Component whole_object(geometry::TriangleMesh mesh);

/// The plane through the component's centre of mass normal to its principal axis `axis` (0, 1 or 2).
geometry::Plane inertial_cut_plane(const Component& component, int axis);

/// One step of the decomposition: the component cut in two (below, above), each with its own mass properties.
/// A side that the plane leaves empty comes back with an empty mesh.
std::pair<Component, Component> cut_in_two(const Component& component, int axis);

struct DecompositionOptions {
  int depth = 1;                              // levels of cuts
  std::array<int, 3> axis_order = {0, 1, 2};  // level k cuts normal to principal axis axis_order[k % 3]
  /// Called after each cut with (cuts done, cuts planned at most); return false to stop early.
  std::function<bool(std::size_t, std::size_t)> progress;
};

struct Decomposition {
  std::vector<Component> nodes;  // nodes[0] is the whole object; parents come before their children
  std::vector<const Component*> leaves() const;
};

/// Cuts every component of each level through its own centre of mass (Algorithm 2, recursively). Throws
/// graspkit::Error when the object is not a closed solid with a positive volume.
Decomposition decompose(const geometry::TriangleMesh& mesh, const DecompositionOptions& options = {});

}  // namespace graspkit::decomposition
