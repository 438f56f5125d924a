// The cap of a cut: the region of the plane inside the solid, bounded by the border edges that the split leaves
// on one side, triangulated without new vertices.
#pragma once

#include "../triangle_mesh.h"

#include <utility>
#include <vector>

namespace graspkit::geometry::detail {

/// `border` holds directed edges (a, b) of the side's open border, all in the plane whose normal's dominant
/// axis is `axis` (its sign `axis_sign`); the side's faces run a→b, so the cap must run b→a. Appends cap
/// triangles to `triangles` and returns their number.
std::size_t triangulate_cap(const std::vector<Vec3>& vertices, const std::vector<std::pair<std::int32_t, std::int32_t>>& border,
                            int axis, std::vector<Triangle>& triangles);

}  // namespace graspkit::geometry::detail
