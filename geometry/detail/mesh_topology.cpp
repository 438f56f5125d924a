#include "mesh_topology.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <utility>

namespace graspkit::geometry::detail {

DisjointSets::DisjointSets(std::size_t n) : parent_(n), size_(n, 1) {
  std::iota(parent_.begin(), parent_.end(), std::size_t(0));
}

std::size_t DisjointSets::find(std::size_t i) {
  while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
  return i;
}

bool DisjointSets::unite(std::size_t a, std::size_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return false;
  if (size_[a] < size_[b]) std::swap(a, b);
  parent_[b] = a;
  size_[a] += size_[b];
  return true;
}

EdgeCounts count_edges(const std::vector<Triangle>& triangles) {
  // Key: the undirected edge (lo, hi) in the high bits, the direction (1 when traversed hi→lo) in bit 0.
  std::vector<std::uint64_t> keys;
  keys.reserve(3 * triangles.size());
  for (const Triangle& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = std::uint32_t(t[k]), b = std::uint32_t(t[(k + 1) % 3]);
      keys.push_back(a < b ? (a << 32) | (b << 1) : (b << 32) | (a << 1) | 1u);
    }
  }
  std::sort(keys.begin(), keys.end());
  EdgeCounts out;
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i, forward = 0, backward = 0;
    for (; j < keys.size() && (keys[j] >> 1) == (keys[i] >> 1); ++j) (keys[j] & 1u ? backward : forward)++;
    const std::size_t incident = forward + backward;
    ++out.edges;
    if (incident == 1) ++out.boundary;
    if (incident > 2) ++out.non_manifold;
    if (incident == 2 && forward != backward) ++out.misoriented;
    out.unmatched_directed += forward > backward ? forward - backward : backward - forward;
    i = j;
  }
  return out;
}

VertexStars vertex_stars(const std::vector<Triangle>& triangles, std::size_t vertex_count) {
  // Compressed rows: the triangles around each vertex.
  std::vector<std::size_t> start(vertex_count + 1, 0);
  for (const Triangle& t : triangles)
    for (std::int32_t v : t) ++start[v + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::size_t> star(start.back());
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (std::int32_t v : triangles[f]) star[fill[v]++] = f;

  VertexStars out;
  DisjointSets connected(vertex_count);
  std::vector<std::pair<std::int32_t, std::size_t>> spokes;  // (other vertex, local triangle index)
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const std::size_t begin = start[v], count = start[v + 1] - begin;
    if (count == 0) continue;
    ++out.used_vertices;
    spokes.clear();
    for (std::size_t i = 0; i < count; ++i) {
      for (std::int32_t w : triangles[star[begin + i]]) {
        if (std::size_t(w) == v) continue;
        spokes.emplace_back(w, i);
        connected.unite(v, w);
      }
    }
    // Triangles around v that share a spoke (v, w) belong to the same fan.
    std::sort(spokes.begin(), spokes.end());
    DisjointSets fans(count);
    std::size_t fan_count = count;
    for (std::size_t i = 1; i < spokes.size(); ++i)
      if (spokes[i].first == spokes[i - 1].first && fans.unite(spokes[i].second, spokes[i - 1].second))
        --fan_count;
    if (fan_count > 1) ++out.non_manifold_vertices;
  }
  for (std::size_t v = 0; v < vertex_count; ++v)
    if (start[v + 1] > start[v] && connected.find(v) == v) ++out.components;
  return out;
}

std::vector<std::vector<std::int32_t>> vertex_connected_groups(const std::vector<Triangle>& triangles,
                                                               const std::vector<std::int32_t>& subset,
                                                               std::size_t vertex_count) {
  DisjointSets connected(vertex_count);
  for (std::int32_t f : subset) {
    const Triangle& t = triangles[std::size_t(f)];
    connected.unite(std::size_t(t[0]), std::size_t(t[1]));
    connected.unite(std::size_t(t[0]), std::size_t(t[2]));
  }
  std::vector<int> group_of(vertex_count, -1);
  std::vector<std::vector<std::int32_t>> out;
  for (std::int32_t f : subset) {
    int& g = group_of[connected.find(std::size_t(triangles[std::size_t(f)][0]))];
    if (g < 0) g = int(out.size()), out.emplace_back();
    out[std::size_t(g)].push_back(f);
  }
  return out;
}

}  // namespace graspkit::geometry::detail
