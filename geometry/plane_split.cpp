#include "plane_split.h"

#include "../common/error.h"
#include "detail/cut_cap.h"

#include <CGAL/Mpzf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

namespace graspkit::geometry {
namespace {

// Which side of the plane: the sign of normal · (v − point), exactly. The double evaluation has a relative
// error below 4 ulps of the sum of magnitudes (three rounded differences, products and two additions); only
// when it cannot decide does the exact evaluation run.
int exact_side(const Vec3& v, const Plane& plane) {
  double sum = 0, magnitude = 0;
  for (int k = 0; k < 3; ++k) {
    const double term = plane.normal[k] * (v[k] - plane.point[k]);
    sum += term;
    magnitude += std::abs(term);
  }
  const double bound = 4 * std::numeric_limits<double>::epsilon() * magnitude + std::numeric_limits<double>::min();
  if (sum > bound) return 1;
  if (sum < -bound) return -1;
  CGAL::Mpzf exact(0);
  for (int k = 0; k < 3; ++k) exact = exact + CGAL::Mpzf(plane.normal[k]) * (CGAL::Mpzf(v[k]) - CGAL::Mpzf(plane.point[k]));
  return exact.sign();
}

double signed_offset(const Vec3& v, const Plane& plane) { return plane.normal.dot(v - plane.point); }

// Where the edge (a, b), a and b strictly on opposite sides, crosses the plane; computed from the endpoint of
// lower index so that the result does not depend on which triangle asks.
Vec3 crossing(const Vec3& a, const Vec3& b, const Plane& plane) {
  const double da = signed_offset(a, plane), db = signed_offset(b, plane);
  const double t = std::clamp(da / (da - db), 0.0, 1.0);
  return a + t * (b - a);
}

std::uint64_t edge_key(std::int32_t a, std::int32_t b) {
  return a < b ? std::uint64_t(a) << 32 | std::uint32_t(b) : std::uint64_t(b) << 32 | std::uint32_t(a);
}

// The output being built for one side: vertices, triangles, where each came from, and the directed edges that
// lie on the cut (between two on-plane vertices), from which the cap's boundary is found.
struct SideBuilder {
  SplitSide& out;
  std::vector<std::int32_t> vertex_id;       // input vertex -> output vertex, -1 if not on this side
  std::vector<std::int32_t> crossing_id;     // crossing -> output vertex
  std::vector<bool> on_cut;                  // output vertex -> lies on the plane
  std::unordered_set<std::uint64_t> cut_edges;  // directed, (a << 32 | b)

  void add(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t source) {
    out.mesh.triangles.push_back({a, b, c});
    out.source_triangle.push_back(source);
  }
  // A triangle of the band: also remember its edges along the cut.
  void add_band(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t source) {
    add(a, b, c, source);
    const std::int32_t t[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      const std::int32_t p = t[k], q = t[(k + 1) % 3];
      if (on_cut[p] && on_cut[q]) cut_edges.insert(std::uint64_t(p) << 32 | std::uint32_t(q));
    }
  }

  // The cut edges with no twin on this side: the boundary the cap must close.
  std::vector<std::pair<std::int32_t, std::int32_t>> border() const {
    std::vector<std::pair<std::int32_t, std::int32_t>> edges;
    std::unordered_map<std::int32_t, int> balance;
    for (std::uint64_t e : cut_edges) {
      const auto a = std::int32_t(e >> 32), b = std::int32_t(e & 0xffffffffu);
      if (cut_edges.count(std::uint64_t(b) << 32 | std::uint32_t(a))) continue;
      edges.emplace_back(a, b);
      ++balance[a];
      --balance[b];
    }
    for (const auto& [v, d] : balance)
      if (d != 0) throw Error("the cut's boundary does not close: the mesh is not closed (repair it first)");
    std::sort(edges.begin(), edges.end());  // determinism: hash order is not
    return edges;
  }
};

}  // namespace

SplitResult split(const TriangleMesh& mesh, const Plane& plane) {
  if (!plane.normal.allFinite() || !plane.point.allFinite() || plane.normal.squaredNorm() == 0)
    throw Error("the cut plane needs a finite point and a non-zero normal");
  const std::vector<Vec3>& position = mesh.vertices;
  const std::size_t nv = position.size();
  std::vector<std::int8_t> side(nv);
  for (std::size_t v = 0; v < nv; ++v) side[v] = std::int8_t(exact_side(position[v], plane));

  auto straddles = [&](const Triangle& t) {
    const int s0 = side[t[0]], s1 = side[t[1]], s2 = side[t[2]];
    return !(s0 == s1 && s1 == s2 && s0 != 0);
  };
  // The band: triangles that touch or cross the plane. Crossings are computed once per edge; one that rounds
  // onto an endpoint puts that endpoint on the plane instead, and the band is found again.
  std::vector<std::int32_t> band;
  std::unordered_map<std::uint64_t, std::int32_t> crossing_of;
  std::vector<Vec3> crossings;
  for (bool snapped = true; snapped;) {
    snapped = false;
    band.clear();
    crossing_of.clear();
    crossings.clear();
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
      if (straddles(mesh.triangles[f])) band.push_back(std::int32_t(f));
    for (std::int32_t f : band) {
      const Triangle& t = mesh.triangles[f];
      for (int k = 0; k < 3; ++k) {
        const std::int32_t a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
        if (side[a] * side[b] >= 0 || crossing_of.count(edge_key(a, b))) continue;
        const Vec3 x = crossing(position[a], position[b], plane);
        if (x == position[a] || x == position[b]) {
          side[x == position[a] ? a : b] = 0;
          snapped = true;
        }
        crossing_of.emplace(edge_key(a, b), std::int32_t(crossings.size()));
        crossings.push_back(x);
      }
    }
  }

  SplitResult result;
  result.cut_vertices = crossings.size();
  SideBuilder below{result.below, std::vector<std::int32_t>(nv, -1), {}, {}, {}};
  SideBuilder above{result.above, std::vector<std::int32_t>(nv, -1), {}, {}, {}};
  std::vector<std::int32_t> on_plane;
  std::size_t count_below = 0, count_above = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    count_below += side[v] <= 0;
    count_above += side[v] >= 0;
    if (side[v] == 0) on_plane.push_back(std::int32_t(v));
  }
  // Room for everything up front: growing million-element arrays costs more than the split itself.
  for (auto [s, n] : {std::pair{&below, count_below}, std::pair{&above, count_above}}) {
    s->out.mesh.vertices.reserve(n + crossings.size());
    s->on_cut.reserve(n + crossings.size());
    s->out.mesh.triangles.reserve(mesh.triangles.size() * n / std::max<std::size_t>(nv, 1) + 3 * band.size());
    s->out.source_triangle.reserve(s->out.mesh.triangles.capacity());
  }
  for (std::size_t v = 0; v < nv; ++v) {
    for (SideBuilder* s : {&below, &above}) {
      if (side[v] == (s == &below ? 1 : -1)) continue;
      s->vertex_id[v] = std::int32_t(s->out.mesh.vertices.size());
      s->out.mesh.vertices.push_back(position[v]);
      s->on_cut.push_back(side[v] == 0);
    }
  }
  for (SideBuilder* s : {&below, &above}) {
    for (const Vec3& x : crossings) {
      s->crossing_id.push_back(std::int32_t(s->out.mesh.vertices.size()));
      s->out.mesh.vertices.push_back(x);
      s->on_cut.push_back(true);
    }
  }

  bool faces_in_plane = false;
  std::vector<bool> in_band(mesh.triangles.size(), false);
  for (std::int32_t f : band) in_band[f] = true;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    const auto source = std::int32_t(f);
    if (!in_band[f]) {
      SideBuilder& s = side[t[0]] < 0 ? below : above;
      s.add(s.vertex_id[t[0]], s.vertex_id[t[1]], s.vertex_id[t[2]], source);
      continue;
    }
    const int s0 = side[t[0]], s1 = side[t[1]], s2 = side[t[2]];
    const bool any_below = s0 < 0 || s1 < 0 || s2 < 0, any_above = s0 > 0 || s1 > 0 || s2 > 0;
    if (!any_below || !any_above) {
      SideBuilder* s = any_below ? &below : &above;
      if (!any_below && !any_above) {  // in the plane: it bounds the solid on the side it faces away from
        faces_in_plane = true;
        const Vec3 normal = (position[t[1]] - position[t[0]]).cross(position[t[2]] - position[t[0]]);
        s = normal.dot(plane.normal) > 0 ? &below : &above;
      }
      s->add_band(s->vertex_id[t[0]], s->vertex_id[t[1]], s->vertex_id[t[2]], source);
      continue;
    }
    auto cut = [&](SideBuilder& s, std::int32_t a, std::int32_t b) {
      return s.crossing_id[crossing_of.at(edge_key(a, b))];
    };
    // Rotate the corners (keeping their cyclic order) so that the odd one out comes first.
    int first = 0;
    if (s0 == 0 || s1 == 0 || s2 == 0) {
      first = s0 == 0 ? 0 : s1 == 0 ? 1 : 2;
    } else {
      first = s0 == s1 ? 2 : s0 == s2 ? 1 : 0;
    }
    const std::int32_t p = t[first], q = t[(first + 1) % 3], r = t[(first + 2) % 3];
    if (side[p] == 0) {  // through a corner: q and r on opposite sides
      SideBuilder& sq = side[q] < 0 ? below : above;
      SideBuilder& sr = side[r] < 0 ? below : above;
      sq.add_band(sq.vertex_id[p], sq.vertex_id[q], cut(sq, q, r), source);
      sr.add_band(sr.vertex_id[p], cut(sr, q, r), sr.vertex_id[r], source);
    } else {  // p alone on its side
      SideBuilder& sp = side[p] < 0 ? below : above;
      SideBuilder& so = side[p] < 0 ? above : below;
      sp.add_band(sp.vertex_id[p], cut(sp, p, q), cut(sp, p, r), source);
      const std::int32_t pq = cut(so, p, q), pr = cut(so, p, r);
      so.add_band(pq, so.vertex_id[q], so.vertex_id[r], source);
      so.add_band(pq, so.vertex_id[r], pr, source);
    }
  }

  Eigen::Index axis = 0;
  plane.normal.cwiseAbs().maxCoeff(&axis);
  TriangleMesh& up = above.out.mesh;
  above.out.cap_triangles = detail::triangulate_cap(up.vertices, above.border(), int(axis), up.triangles);
  if (faces_in_plane) {  // the two sides' borders differ by the faces in the plane: a cap each
    TriangleMesh& down = below.out.mesh;
    below.out.cap_triangles = detail::triangulate_cap(down.vertices, below.border(), int(axis), down.triangles);
  } else {  // the same cap, turned over, in the other side's numbering
    std::unordered_map<std::int32_t, std::int32_t> to_below;
    for (std::int32_t v : on_plane) to_below.emplace(above.vertex_id[v], below.vertex_id[v]);
    for (std::size_t c = 0; c < crossings.size(); ++c) to_below.emplace(above.crossing_id[c], below.crossing_id[c]);
    for (std::size_t i = up.triangles.size() - above.out.cap_triangles; i < up.triangles.size(); ++i) {
      const Triangle& t = up.triangles[i];
      below.out.mesh.triangles.push_back({to_below.at(t[0]), to_below.at(t[2]), to_below.at(t[1])});
    }
    below.out.cap_triangles = above.out.cap_triangles;
  }
  for (SideBuilder* s : {&below, &above}) {
    TriangleMesh& m = s->out.mesh;
    s->out.source_triangle.resize(m.triangles.size(), -1);
    if (m.triangles.empty()) {
      m.vertices.clear();
    } else if (!on_plane.empty()) {
      remove_unused_vertices(m);  // on-plane vertices that only the other side uses
    }
  }
  return result;
}

}  // namespace graspkit::geometry
