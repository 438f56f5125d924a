// Topology of an indexed triangle list without a half-edge structure, so that it works on any input, however
// broken (a Surface_mesh cannot even hold a non-manifold edge). O(F log F) by sorting edge keys.
#pragma once

#include "../triangle_mesh.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace graspkit::geometry::detail {

struct EdgeCounts {
  std::size_t edges = 0;               // undirected
  std::size_t boundary = 0;            // on one triangle
  std::size_t non_manifold = 0;        // on three or more
  std::size_t misoriented = 0;         // on two, traversed the same way by both
  std::size_t unmatched_directed = 0;  // sum over edges of |#(a→b) − #(b→a)|
};

/// `triangles` must have three distinct indices each.
EdgeCounts count_edges(const std::vector<Triangle>& triangles);

struct VertexStars {
  std::size_t used_vertices = 0;
  std::size_t non_manifold_vertices = 0;  // the triangles around it form two or more edge-connected fans
  std::size_t components = 0;             // of triangles connected through shared vertices
};

VertexStars vertex_stars(const std::vector<Triangle>& triangles, std::size_t vertex_count);

/// The triangles `subset` (indices into `triangles`) grouped by the components they form through shared
/// vertices: each group in the subset's order, the groups in the order of their first triangle.
std::vector<std::vector<std::int32_t>> vertex_connected_groups(const std::vector<Triangle>& triangles,
                                                               const std::vector<std::int32_t>& subset,
                                                               std::size_t vertex_count);

/// Disjoint sets over 0..n-1 with path halving and union by size.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n);
  std::size_t find(std::size_t i);
  bool unite(std::size_t a, std::size_t b);  // false when already joined

 private:
  std::vector<std::size_t> parent_, size_;
};

}  // namespace graspkit::geometry::detail
