#include "plane_split.h"

#include "../common/error.h"
#include "detail/cut_cap.h"
#include "detail/mesh_topology.h"

#include <CGAL/Mpzf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include <sys/mman.h>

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
  const double bound =
      4 * std::numeric_limits<double>::epsilon() * magnitude + std::numeric_limits<double>::min();
  if (sum > bound) return 1;
  if (sum < -bound) return -1;
  CGAL::Mpzf exact(0);
  for (int k = 0; k < 3; ++k)
    exact = exact + CGAL::Mpzf(plane.normal[k]) * (CGAL::Mpzf(v[k]) - CGAL::Mpzf(plane.point[k]));
  return exact.sign();
}

// Reserves room for n elements and asks the kernel for huge pages there: a million-triangle split writes some
// 30 MB of fresh memory, and on 4 KB pages the page faults alone cost as much as the split's own work.
template <typename T>
void reserve_fresh(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(v.data()) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(v.data() + v.capacity())) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

double signed_offset(const Vec3& v, const Plane& plane) { return plane.normal.dot(v - plane.point); }

// Where along the edge (a, b), a and b strictly on opposite sides, the plane crosses it: a + t (b − a).
// Computed from the endpoint of lower index, so that it does not depend on which triangle asks.
double crossing_parameter(const Vec3& a, const Vec3& b, const Plane& plane) {
  const double da = signed_offset(a, plane), db = signed_offset(b, plane);
  return std::clamp(da / (da - db), 0.0, 1.0);
}

// A crossing this close to an endpoint (as a fraction of the edge) is that endpoint: otherwise the crossings
// of the endpoint's edges would lie within rounding of it and of each other, and the cap could not tell them
// apart.
constexpr double kSnap = 1e-9;

std::uint64_t edge_key(std::int32_t a, std::int32_t b) {
  return a < b ? std::uint64_t(a) << 32 | std::uint32_t(b) : std::uint64_t(b) << 32 | std::uint32_t(a);
}

// The output being built for one side. Its vertices are laid out as [strictly on this side][on the
// plane][crossings], so that the cut's vertices are the tail: a vertex lies on the cut iff its index is at
// least `first_on_plane`.
struct SideBuilder {
  SplitSide& out;
  std::int32_t first_on_plane = 0, first_crossing = 0;
  // How often each directed edge between two cut vertices, (a << 32 | b), bounds a band triangle (a mesh of
  // overlapping solids, or a part of one with its caps, has edges more than once).
  std::unordered_map<std::uint64_t, int> cut_edges;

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
      if (p >= first_on_plane && q >= first_on_plane) ++cut_edges[std::uint64_t(p) << 32 | std::uint32_t(q)];
    }
  }

  // The cut edges not cancelled by their twins, each as often as it is in excess: the boundary the cap must
  // close.
  std::vector<detail::DirectedEdge> border() const {
    std::vector<detail::DirectedEdge> edges;
    std::unordered_map<std::int32_t, int> balance;
    for (const auto& [e, times] : cut_edges) {
      const auto a = std::int32_t(e >> 32), b = std::int32_t(e & 0xffffffffu);
      const auto twin = cut_edges.find(std::uint64_t(b) << 32 | std::uint32_t(a));
      const int excess = times - (twin == cut_edges.end() ? 0 : twin->second);
      for (int k = 0; k < excess; ++k) edges.emplace_back(a, b);
      balance[a] += std::max(excess, 0);
      balance[b] -= std::max(excess, 0);
    }
    for (const auto& [v, d] : balance)
      if (d != 0) throw Error("the cut's boundary does not close: the mesh is not closed (repair it first)");
    std::sort(edges.begin(), edges.end());  // determinism: hash order is not
    return edges;
  }

  // Closes this side with a cap computed for it (shift 0) or for the other side, in whose numbering the cut's
  // vertices lie `shift` further on (turned over, then). The band triangles from `first_band` on are welded
  // where the cap merged vertices and split where it passes through a vertex inside one of their edges.
  void close(const detail::Cap& cap, std::int32_t shift, bool turned, std::size_t first_band) {
    auto& triangles = out.mesh.triangles;
    auto& vertices = out.mesh.vertices;
    vertices.insert(vertices.end(), cap.new_vertices.begin(), cap.new_vertices.end());
    if (!cap.merged.empty() || !cap.subdivided.empty()) {
      std::unordered_map<std::int32_t, std::int32_t> weld;
      for (const auto& [from, to] : cap.merged) weld.emplace(from + shift, to + shift);
      // Undirected edge -> where its vertices start from, and the vertices.
      std::unordered_map<std::uint64_t, std::pair<std::int32_t, const std::vector<std::int32_t>*>> inside;
      for (const auto& [edge, path] : cap.subdivided)
        inside.emplace(edge_key(edge.first + shift, edge.second + shift),
                       std::make_pair(edge.first + shift, &path));
      std::vector<Triangle> band(triangles.begin() + std::ptrdiff_t(first_band), triangles.end());
      std::vector<std::int32_t> source(out.source_triangle.begin() + std::ptrdiff_t(first_band),
                                       out.source_triangle.end());
      triangles.resize(first_band);
      out.source_triangle.resize(first_band);
      while (!band.empty()) {
        Triangle t = band.back();
        const std::int32_t from = source.back();
        band.pop_back();
        source.pop_back();
        for (std::int32_t& x : t)
          if (const auto w = weld.find(x); w != weld.end()) x = w->second;
        if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) continue;  // welded flat
        int k = 0;
        auto it = inside.end();
        while (k < 3 && (it = inside.find(edge_key(t[k], t[(k + 1) % 3]))) == inside.end()) ++k;
        if (it == inside.end()) {
          add(t[0], t[1], t[2], from);
          continue;
        }
        // A fan from the opposite corner over the edge's vertices, in the edge's direction in this triangle;
        // each piece is looked at again (a triangle in the plane may have more than one such edge).
        const std::int32_t a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
        std::vector<std::int32_t> run{a};
        for (std::int32_t x : *it->second.second) run.push_back(x + shift);
        if (it->second.first != a) std::reverse(run.begin() + 1, run.end());
        run.push_back(b);
        for (std::size_t i = 0; i + 1 < run.size(); ++i) {
          band.push_back({run[i], run[i + 1], c});
          source.push_back(from);
        }
      }
    }
    out.cap_triangles = cap.triangles.size();
    for (const Triangle& t : cap.triangles)
      triangles.push_back(turned ? Triangle{t[0] + shift, t[2] + shift, t[1] + shift} : t);
  }

  // Drops cut vertices that no triangle of this side uses (the surface touched the plane from the other side,
  // or the cap welded them). Only the band and cap triangles, from `first_band` on, can refer to them.
  void drop_unused_cut_vertices(std::size_t first_band) {
    auto& triangles = out.mesh.triangles;
    std::vector<std::int32_t> remap(out.mesh.vertices.size() - first_on_plane, -1);
    for (std::size_t i = first_band; i < triangles.size(); ++i)
      for (std::int32_t v : triangles[i])
        if (v >= first_on_plane) remap[v - first_on_plane] = 0;
    if (std::find(remap.begin(), remap.end(), -1) == remap.end()) return;
    std::int32_t next = first_on_plane;
    for (std::size_t k = 0; k < remap.size(); ++k) {
      if (remap[k] < 0) continue;
      remap[k] = next;
      out.mesh.vertices[next++] = out.mesh.vertices[first_on_plane + k];
    }
    out.mesh.vertices.resize(next);
    for (std::size_t i = first_band; i < triangles.size(); ++i)
      for (std::int32_t& v : triangles[i])
        if (v >= first_on_plane) v = remap[v - first_on_plane];
  }
};

// The triangles that touch or cross the plane and the points where their edges cross it.
struct Band {
  std::vector<std::int32_t> triangles;
  std::unordered_map<std::uint64_t, std::int32_t> crossing_of;  // edge_key -> index in crossings
  std::vector<Vec3> crossings;
};

bool straddles(const Triangle& t, const std::vector<std::int8_t>& side) {
  const int s0 = side[t[0]], s1 = side[t[1]], s2 = side[t[2]];
  return !(s0 == s1 && s1 == s2 && s0 != 0);
}

// Crossings are computed once per edge; one within kSnap of an endpoint puts that endpoint on the plane
// instead (in `side`), and the band is found again.
Band find_band(const TriangleMesh& mesh, const Plane& plane, std::vector<std::int8_t>& side) {
  const std::vector<Vec3>& position = mesh.vertices;
  Band out;
  for (bool snapped = true; snapped;) {
    snapped = false;
    out = Band{};
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
      if (straddles(mesh.triangles[f], side)) out.triangles.push_back(std::int32_t(f));
    for (std::int32_t f : out.triangles) {
      const Triangle& t = mesh.triangles[f];
      for (int k = 0; k < 3; ++k) {
        const std::int32_t a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
        if (side[a] * side[b] >= 0 || out.crossing_of.count(edge_key(a, b))) continue;
        const double along = crossing_parameter(position[a], position[b], plane);
        if (along <= kSnap || along >= 1 - kSnap) {
          side[along <= kSnap ? a : b] = 0;
          snapped = true;
        }
        const Vec3 x = position[a] + along * (position[b] - position[a]);
        out.crossing_of.emplace(edge_key(a, b), std::int32_t(out.crossings.size()));
        out.crossings.push_back(x);
      }
    }
  }
  return out;
}

// The band's triangles, each to the side it touches from or cut in two or three by the plane; true when some
// lie in the plane (then each side needs a cap of its own).
bool split_band(const TriangleMesh& mesh, const Plane& plane, const std::vector<std::int8_t>& side,
                const std::vector<std::int32_t>& local, const Band& cut_band, SideBuilder& below,
                SideBuilder& above) {
  const std::vector<Vec3>& position = mesh.vertices;
  auto builder = [&](int side_sign) -> SideBuilder& { return side_sign < 0 ? below : above; };
  auto id = [&](SideBuilder& s, std::int32_t i) {
    return side[i] == 0 ? s.first_on_plane + local[i] : local[i];
  };
  auto cut = [&](SideBuilder& s, std::int32_t a, std::int32_t b) {
    return s.first_crossing + cut_band.crossing_of.at(edge_key(a, b));
  };
  bool faces_in_plane = false;
  for (std::int32_t f : cut_band.triangles) {
    const Triangle& t = mesh.triangles[f];
    const int s0 = side[t[0]], s1 = side[t[1]], s2 = side[t[2]];
    const bool any_below = s0 < 0 || s1 < 0 || s2<0, any_above = s0> 0 || s1 > 0 || s2 > 0;
    if (!any_below || !any_above) {  // touches the plane from one side
      SideBuilder* s = any_below ? &below : &above;
      if (!any_below && !any_above) {  // in the plane: it bounds the solid on the side it faces away from
        faces_in_plane = true;
        const Vec3 normal = (position[t[1]] - position[t[0]]).cross(position[t[2]] - position[t[0]]);
        s = normal.dot(plane.normal) > 0 ? &below : &above;
      }
      s->add_band(id(*s, t[0]), id(*s, t[1]), id(*s, t[2]), f);
      continue;
    }
    // Rotate the corners (keeping their cyclic order) so that the odd one out comes first.
    int first = 0;
    if (s0 == 0 || s1 == 0 || s2 == 0) {
      first = s0 == 0 ? 0 : s1 == 0 ? 1 : 2;
    } else {
      first = s0 == s1 ? 2 : s0 == s2 ? 1 : 0;
    }
    const std::int32_t p = t[first], q = t[(first + 1) % 3], r = t[(first + 2) % 3];
    if (side[p] == 0) {  // through a corner: q and r on opposite sides
      SideBuilder& sq = builder(side[q]);
      SideBuilder& sr = builder(side[r]);
      sq.add_band(id(sq, p), id(sq, q), cut(sq, q, r), f);
      sr.add_band(id(sr, p), cut(sr, q, r), id(sr, r), f);
    } else {  // p alone on its side
      SideBuilder& sp = builder(side[p]);
      SideBuilder& so = builder(-side[p]);
      sp.add_band(id(sp, p), cut(sp, p, q), cut(sp, p, r), f);
      const std::int32_t pq = cut(so, p, q), pr = cut(so, p, r);
      so.add_band(pq, id(so, q), id(so, r), f);
      so.add_band(pq, id(so, r), pr, f);
    }
  }

  return faces_in_plane;
}

// The split of the whole mesh with one cap per side; `loops_meet` says whether its loops crossed, touched or
// overlapped, or covered a region more than once.
SplitResult split_at_once(const TriangleMesh& mesh, const Plane& plane, bool& loops_meet) {
  const std::vector<Vec3>& position = mesh.vertices;
  const std::size_t nv = position.size();
  std::vector<std::int8_t> side(nv);
  for (std::size_t i = 0; i < nv; ++i) side[i] = std::int8_t(exact_side(position[i], plane));

  Eigen::Index axis = 0;
  plane.normal.cwiseAbs().maxCoeff(&axis);
  const Band cut_band = find_band(mesh, plane, side);
  const std::vector<std::int32_t>& band = cut_band.triangles;
  const std::vector<Vec3>& crossings = cut_band.crossings;
  SplitResult result;
  result.cut_vertices = crossings.size();
  SideBuilder below{result.below, 0, 0, {}}, above{result.above, 0, 0, {}};
  auto builder = [&](int side_sign) -> SideBuilder& { return side_sign < 0 ? below : above; };

  // Vertex numbering: `local[v]` is v's index on its own side, or, for a vertex on the plane, its rank among
  // those, which both sides place after their own vertices.
  std::vector<std::int32_t> local;
  reserve_fresh(local, nv);
  local.resize(nv);
  std::vector<std::int32_t> on_plane;
  std::int32_t strict[2] = {0, 0};  // below, above
  for (std::size_t i = 0; i < nv; ++i) {
    if (side[i] == 0) {
      local[i] = std::int32_t(on_plane.size());
      on_plane.push_back(std::int32_t(i));
    } else {
      local[i] = strict[side[i] > 0]++;
    }
  }
  for (int k = 0; k < 2; ++k) {
    SideBuilder& s = k ? above : below;
    s.first_on_plane = strict[k];
    s.first_crossing = strict[k] + std::int32_t(on_plane.size());
    std::vector<Vec3>& out = s.out.mesh.vertices;
    reserve_fresh(out, std::size_t(s.first_crossing) + crossings.size());
    out.resize(std::size_t(s.first_crossing) + crossings.size());
    std::copy(crossings.begin(), crossings.end(), out.begin() + s.first_crossing);
    for (std::size_t i = 0; i < on_plane.size(); ++i) out[s.first_on_plane + i] = position[on_plane[i]];
  }
  for (std::size_t i = 0; i < nv; ++i)
    if (side[i] != 0) builder(side[i]).out.mesh.vertices[local[i]] = position[i];

  // Triangles strictly on one side, as they are (the bulk of the work), then the band.
  for (SideBuilder* s : {&below, &above}) {
    const std::size_t n =
        mesh.triangles.size() * std::size_t(s->first_on_plane) / std::max<std::size_t>(nv, 1);
    reserve_fresh(s->out.mesh.triangles, n + 4 * band.size());
    reserve_fresh(s->out.source_triangle, n + 4 * band.size());
  }
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    if (straddles(t, side)) continue;
    builder(side[t[0]]).add(local[t[0]], local[t[1]], local[t[2]], std::int32_t(f));
  }
  const std::size_t first_band[2] = {below.out.mesh.triangles.size(), above.out.mesh.triangles.size()};
  const bool faces_in_plane = split_band(mesh, plane, side, local, cut_band, below, above);

  const detail::Cap cap = detail::triangulate_cap(above.out.mesh.vertices, above.border(), plane, int(axis));
  above.close(cap, 0, false, first_band[1]);
  loops_meet = cap.loops_meet || cap.covered_twice;
  if (faces_in_plane) {  // the two sides' borders differ by the faces in the plane: a cap each
    const detail::Cap own =
        detail::triangulate_cap(below.out.mesh.vertices, below.border(), plane, int(axis));
    loops_meet = loops_meet || own.loops_meet || own.covered_twice;
    below.close(own, 0, false, first_band[0]);
  } else  // the same cap, turned over, in the other side's numbering: only the cut's tail differs
    below.close(cap, below.first_on_plane - above.first_on_plane, true, first_band[0]);
  for (int k = 0; k < 2; ++k) {
    SideBuilder& s = k ? above : below;
    TriangleMesh& m = s.out.mesh;
    s.out.source_triangle.resize(m.triangles.size(), -1);
    if (m.triangles.empty())
      m.vertices.clear();
    else
      s.drop_unused_cut_vertices(first_band[k]);
  }
  return result;
}

// Each connected shell of `mesh` on its own, with the input triangle each of its triangles is.
std::vector<std::pair<TriangleMesh, std::vector<std::int32_t>>> shells(const TriangleMesh& mesh) {
  std::vector<std::int32_t> all(mesh.triangles.size());
  std::iota(all.begin(), all.end(), 0);
  std::vector<std::int32_t> local(mesh.vertices.size(), -1);
  std::vector<std::pair<TriangleMesh, std::vector<std::int32_t>>> out;
  for (auto& group : detail::vertex_connected_groups(mesh.triangles, all, mesh.vertices.size())) {
    auto& [shell, source] = out.emplace_back();
    for (std::int32_t f : group) {
      Triangle own;
      for (int k = 0; k < 3; ++k) {
        std::int32_t& v = local[std::size_t(mesh.triangles[std::size_t(f)][k])];
        if (v < 0)
          v = std::int32_t(shell.vertices.size()),
          shell.vertices.push_back(mesh.vertices[mesh.triangles[std::size_t(f)][k]]);
        own[k] = v;
      }
      shell.triangles.push_back(own);
    }
    source = std::move(group);
  }
  return out;
}

void append(SplitSide& to, const SplitSide& from, const std::vector<std::int32_t>& source) {
  const auto shift = std::int32_t(to.mesh.vertices.size());
  to.mesh.vertices.insert(to.mesh.vertices.end(), from.mesh.vertices.begin(), from.mesh.vertices.end());
  for (const Triangle& t : from.mesh.triangles)
    to.mesh.triangles.push_back({t[0] + shift, t[1] + shift, t[2] + shift});
  for (std::int32_t s : from.source_triangle)
    to.source_triangle.push_back(s < 0 ? -1 : source[std::size_t(s)]);
  to.cap_triangles += from.cap_triangles;
}

}  // namespace

SplitResult split(const TriangleMesh& mesh, const Plane& plane) {
  if (!plane.normal.allFinite() || !plane.point.allFinite() || plane.normal.squaredNorm() == 0)
    throw Error("the cut plane needs a finite point and a non-zero normal");
  bool loops_meet = false;
  SplitResult whole = split_at_once(mesh, plane, loops_meet);
  if (!loops_meet) return whole;
  // Loops that meet, or nest to cover a region twice, may be separate shells that overlap (a handle through a
  // wall): each shell's section is capped on its own, so a side is the shells' pieces, each closed and
  // edge-manifold, rather than one cap covering the overlap twice. A shell whose own loops cross keeps the
  // winding-number cap.
  const auto pieces = shells(mesh);
  if (pieces.size() < 2) return whole;
  SplitResult out;
  for (const auto& [shell, source] : pieces) {
    bool meet = false;
    const SplitResult part = split_at_once(shell, plane, meet);
    append(out.below, part.below, source);
    append(out.above, part.above, source);
    out.cut_vertices += part.cut_vertices;
  }
  return out;
}

}  // namespace graspkit::geometry
