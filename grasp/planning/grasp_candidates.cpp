#include "grasp_candidates.h"

#include "../../common/error.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>

namespace graspkit::grasp {
namespace {

constexpr int kSurfaceAims = 48;     // gripper3's, a few microseconds a candidate
constexpr int kArticulatedAims = 4;  // an articulated hand's, a closing of every finger a candidate
constexpr int kThinAims = 8;         // and its aims on thin material, spread over it
constexpr int kThinPool = 96;        // surface points drawn for those
constexpr int kDrawsPerAim = 64;     // tries to draw a surface point inside a component's region
constexpr int kExtraPhases = 3;      // the extra directions' turn combs, each shifted by a third of a step

void set_frame_and_extent(GraspTarget& t, const geometry::MassProperties& mass,
                          const geometry::TriangleMesh& mesh) {
  t.center_of_mass = mass.center_of_mass;
  t.frame = geometry::principal_frame(mass.inertia);
  t.extent.setZero();
  for (const Vec3& v : mesh.vertices) {
    const Vec3 local = t.frame.axes.transpose() * (v - t.center_of_mass);
    for (int k = 0; k < 3; ++k) {
      t.extent(k, 0) = std::max(t.extent(k, 0), -local[k]);
      t.extent(k, 1) = std::max(t.extent(k, 1), local[k]);
    }
  }
}

// Points of the surface that admit a contact, with their triangles' normals: aims besides the principal axes,
// so that thin parts off them, a handle, a rim, a plate's brim, get approach lines through them. `count` of
// them drawn area-weighted and seeded; then up to `thin_count` more on thin material, spread over it (a few
// aims drawn where the area is can all land on a plate's well and none on its brim), from kThinPool draws of
// their own seeded stream, so that an object without thin material keeps the same aims. `thin`: the
// material behind the point ends within a quarter of the object's thinnest width (a wall, a rim, a brim; not
// a bottle's shoulder).
struct SurfacePoint {
  Vec3 point, normal;
  bool thin = false;
};
std::vector<SurfacePoint> surface_aims(const GraspTarget& target, int count, int thin_count,
                                       std::mt19937_64& random, std::mt19937_64& spread) {
  if (count <= 0) return {};
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const geometry::TriangleMesh& mesh = target.surface->mesh();
  std::vector<double> area(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    area[t] = (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                  .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]])
                  .norm();
  }
  std::discrete_distribution<std::size_t> pick(area.begin(), area.end());
  const double thinnest = (target.extent.col(0) + target.extent.col(1)).minCoeff();
  const auto draw = [&](std::mt19937_64& stream) -> std::optional<SurfacePoint> {
    const std::size_t t = pick(stream);
    double u = unit(stream), v = unit(stream);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Vec3& a = mesh.vertices[mesh.triangles[t][0]];
    const Vec3 p =
        a + u * (mesh.vertices[mesh.triangles[t][1]] - a) + v * (mesh.vertices[mesh.triangles[t][2]] - a);
    if (!target.admits_contact(p)) return std::nullopt;
    const Vec3& n = target.surface->normal(int(t));
    return SurfacePoint{p, n, bool(target.surface->first_hit(p - 1e-9 * thinnest * n, -n, 0.25 * thinnest))};
  };
  std::vector<SurfacePoint> points;
  for (int draws = 0; int(points.size()) < count && draws < count * kDrawsPerAim; ++draws)
    if (const auto point = draw(random)) points.push_back(*point);
  std::vector<SurfacePoint> pool;  // thin points, for the spread ones
  for (int draws = 0; thin_count > 0 && draws < kThinPool; ++draws)
    if (const auto point = draw(spread); point && point->thin) pool.push_back(*point);
  // Taken in the order drawn, each farther than a sixth of the object's largest width from every aim: spread
  // evenly, where the farthest point first would put them all on the material's edges.
  const double apart = (target.extent.col(0) + target.extent.col(1)).maxCoeff() / 6;
  int added = 0;
  for (const SurfacePoint& candidate : pool) {
    if (added == thin_count) break;
    if (std::all_of(points.begin(), points.end(),
                    [&](const SurfacePoint& aim) { return (aim.point - candidate.point).norm() > apart; }))
      points.push_back(candidate), ++added;
  }
  return points;
}

// The indices of the (at most) two points of `points` nearest to points[o], nearest first.
std::vector<int> two_nearest(const std::vector<Vec3>& points, std::size_t o) {
  std::vector<int> others;
  for (std::size_t q = 0; q < points.size(); ++q)
    if (q != o) others.push_back(int(q));
  std::sort(others.begin(), others.end(), [&](int a, int b) {
    return (points[a] - points[o]).squaredNorm() < (points[b] - points[o]).squaredNorm();
  });
  others.resize(std::min<std::size_t>(2, others.size()));
  return others;
}

// An approach direction of the sampling: the axis it runs along (the one its origins are not displaced on),
// the shift of its turn comb, and what kind it is.
struct Direction {
  Vec3 approach;
  int axis;
  double shift = 0;  // of the turn comb, in steps
  bool leading = false;
  bool axis_aligned = false;  // one of the six inertial directions
  // Each thin aim's own approach, towards the centre of mass or square to that: see sampled_directions.
  enum class Along { no, inwards, sideways } along_surface = Along::no;
};

// The six inertial axis directions, then (a hand on no arm) two along the surface, then those the caller adds
// (an arm's easiest approaches). The extra directions come kExtraPhases times, their turn combs shifted by a
// fraction of a step each: an arm reaches a narrow band of turns (a person's wrist), which a comb of a few
// turns may straddle.
std::vector<Direction> sampled_directions(const Eigen::Matrix3d& axes, const std::vector<SurfacePoint>& aims,
                                          const std::vector<Vec3>& extra_directions) {
  std::vector<Direction> directions;
  for (int k = 0; k < 3; ++k)
    for (double sign : {1.0, -1.0}) directions.push_back({sign * axes.col(k), k, 0, false, true});
  // A hand on no arm also comes along the surface at each aim on thin material, turns starting across the
  // surface: towards the centre of mass, across a plate's brim from its edge, down a bowl's wall from above
  // its rim; and square to that, along a brim's chord, where fingers longer than the brim is wide find it
  // under both pads. No inertial direction does either where the aim lies off the axes. (On thick material
  // such frames pinched a bottle's shoulder, far from its centre of mass: high epsilon, and the human hand's
  // grasps of the bottles held 5 of 30 times in MuJoCo, against 20 without.) These directions' other origins
  // repeat the first direction's frames, whose ties cost evaluations only.
  if (extra_directions.empty() &&
      std::any_of(aims.begin(), aims.end(), [](const SurfacePoint& p) { return p.thin; }))
    for (const Direction::Along along : {Direction::Along::inwards, Direction::Along::sideways})
      directions.push_back({axes.col(0), 0, 0, false, false, along});
  for (int shift = 0; shift < kExtraPhases; ++shift)
    for (const Vec3& d : extra_directions) {
      int along = 0;
      (axes.transpose() * d).cwiseAbs().maxCoeff(&along);
      directions.push_back({d.normalized(), along, double(shift) / kExtraPhases, shift == 0});
    }
  return directions;
}

// The approach along the surface at `at`, towards `centre` (against the surface where the centre lies
// straight behind it) or, `sideways`, square to that in the surface's plane; and the reference its turns
// start from: across the surface.
std::pair<Vec3, Vec3> along_surface(const SurfacePoint& at, const Vec3& centre, const Eigen::Matrix3d& axes,
                                    bool sideways) {
  const Vec3 inward = centre - at.point;
  const Vec3 along = inward - inward.dot(at.normal) * at.normal;
  const bool towards = along.norm() > 1e-6 * inward.norm() && along.norm() > 0;
  Vec3 approach = towards ? Vec3(along.normalized()) : Vec3(-at.normal);
  if (sideways) {
    const Vec3 square = at.normal.cross(towards ? approach : Vec3(axes.col(0)));
    approach = square.norm() > 1e-6 ? square.normalized() : at.normal.cross(axes.col(1)).normalized();
  }
  const Vec3 reference = at.normal.cross(approach).norm() > 1e-6
                             ? at.normal
                             : Vec3(axes.col(approach.cross(axes.col(0)).norm() > 0.5 ? 0 : 1));
  return {approach, reference};
}

}  // namespace

GraspTarget GraspTarget::of(const geometry::SurfaceQueries& surface) {
  GraspTarget t;
  t.surface = &surface;
  const geometry::MassProperties mass = geometry::mass_properties(surface.mesh());
  if (!(mass.volume > 0))
    throw Error("the object to grasp must be a closed, outward-oriented mesh with volume");
  set_frame_and_extent(t, mass, surface.mesh());
  t.far = 2 * (t.extent.col(0) + t.extent.col(1)).norm() + 1.0;
  return t;
}

GraspTarget GraspTarget::of_component(const geometry::SurfaceQueries& object,
                                      const decomposition::Component& component) {
  if (!(component.mass.volume > 0)) throw Error("the component to grasp has no volume");
  GraspTarget t;
  t.surface = &object;
  set_frame_and_extent(t, component.mass, component.mesh);
  t.region = component.region;
  // The whole object lies within its bounding box's diagonal of any point of the component.
  const geometry::BoundingBox& box = object.bounds();
  t.far = 2 * (box.max - box.min).norm() + 1.0;
  return t;
}

bool GraspTarget::admits_contact(const Vec3& p) const {
  for (const geometry::Plane& plane : region)
    if (plane.normal.dot(p - plane.point) > 0) return false;
  return true;
}

Pose GraspFrame::pose(const Vec3& at) const {
  const Vec3 z = approach.normalized();
  const Vec3 u = (reference - reference.dot(z) * z).normalized();
  const Vec3 x = std::cos(turn) * u + std::sin(turn) * z.cross(u);
  Pose p = Pose::Identity();
  p.linear() << x, z.cross(x), z;
  p.translation() = at;
  return p;
}

CandidateSpace::CandidateSpace(const HandModel& hand, const GraspTarget& target, std::uint64_t seed,
                               int rotations, const std::vector<double>& displacements,
                               const std::vector<Vec3>& extra_directions) {
  const bool gripper = hand.contact_model == ContactModel::gripper3;
  rotations_ = rotations > 0 ? rotations : hand.rotations;
  postures_ = gripper ? 1 : int(hand.postures.size());
  standoffs_ = gripper ? 1 : int(hand.standoffs.size());
  const std::vector<double>& fractions = displacements.empty() ? hand.displacements : displacements;
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // The inertial directions' turns start on an inertial axis (a jaw closes across the thinnest width, fingers
  // lie along an axis); the seed turns the combs of the directions an arm adds and of the frames through
  // surface points, which have no such axis.
  const double phase = unit(random);
  const Eigen::Matrix3d& axes = target.frame.axes;
  // A hand also aims at points of the surface (area-weighted, seeded): thin parts off the principal axes, a
  // handle, a rim, a plate's brim, get lines through them; an articulated hand, with few such aims, also at
  // points spread over the thin material. An articulated hand on an arm does not: the arm's own approaches
  // lead its search, and aims there drew a person's hand-over (the mustard bottle between a UR5e and a
  // person) into 24 tries without a pair where one try found it.
  const int aims = gripper ? kSurfaceAims : extra_directions.empty() ? kArticulatedAims : 0;
  std::mt19937_64 spread(seed ^ 0x9E3779B97F4A7C15ull);
  const std::vector<SurfacePoint> surface_points =
      surface_aims(target, aims, gripper ? 0 : kThinAims, random, spread);
  const std::vector<Direction> directions = sampled_directions(axes, surface_points, extra_directions);
  std::vector<Vec3> first_origins;  // of the first direction, which the along-surface one shares
  for (std::size_t index = 0; index < directions.size(); ++index) {
    const Direction& direction = directions[index];
    const Vec3 reference = axes.col((direction.axis + 1) % 3);
    if (direction.leading)
      leading_directions_.push_back(int(frames_.size()) / (origins_ > 0 ? origins_ * rotations_ : 1));
    std::vector<Vec3> origins{target.center_of_mass};  // the first frame at the centre of mass
    const bool surface_direction = direction.along_surface != Direction::Along::no;
    for (int j = 0; j < 3 && !surface_direction; ++j) {
      // The palm of an articulated hand slides along the approach line: moving along it changes nothing.
      if (j == direction.axis && !gripper) continue;
      for (double f : fractions) {
        const double reach = f < 0 ? target.extent(j, 0) : target.extent(j, 1);
        const double jitter = 1 + 0.1 * (unit(random) - 0.5);
        origins.push_back(target.center_of_mass + f * jitter * reach * axes.col(j));
      }
    }
    const std::size_t on_axes =
        surface_direction ? first_origins.size() - surface_points.size() : origins.size();
    if (surface_direction)
      origins = first_origins;  // and their frames, but at thin aims
    else
      for (const SurfacePoint& aim : surface_points) origins.push_back(aim.point);
    if (index == 0) first_origins = origins;
    origins_ = int(origins.size());  // the same count for every direction
    for (std::size_t o = 0; o < origins.size(); ++o) near_origins_.push_back(two_nearest(origins, o));
    for (std::size_t o = 0; o < origins.size(); ++o) {
      // Aligned: an inertial direction through a point of the axes (a surface aim, a handle, is not), or an
      // approach along the surface, whose turns start across it. The along-surface directions' frames
      // elsewhere are the first direction's.
      const bool surface_frame = surface_direction && o >= on_axes && surface_points[o - on_axes].thin;
      const bool aligned = (direction.axis_aligned && o < on_axes) || surface_frame;
      const auto [approach, turned_from] =
          surface_frame ? along_surface(surface_points[o - on_axes], target.center_of_mass, axes,
                                        direction.along_surface == Direction::Along::sideways)
                        : std::make_pair(direction.approach, reference);
      for (int r = 0; r < rotations_; ++r)
        frames_.push_back(
            surface_direction && !surface_frame
                ? frames_[o * std::size_t(rotations_) + std::size_t(r)]  // direction 0's
                : GraspFrame{origins[o], approach, turned_from,
                             2 * M_PI * (r + direction.shift + (aligned ? 0 : phase)) / rotations_});
    }
  }
}

std::vector<int> CandidateSpace::leading(std::uint64_t seed) const {
  // Every turn at the centre of mass of each added direction, with a seeded posture and standoff.
  std::mt19937_64 random(seed ^ 0xD1B54A32D192ED03ull);
  std::vector<int> out;
  for (int direction : leading_directions_)
    for (int r = 0; r < rotations_; ++r)
      out.push_back(id({index(direction, 0, r), int(random() % std::uint64_t(postures_)),
                        int(random() % std::uint64_t(standoffs_))}));
  return out;
}

std::vector<int> CandidateSpace::neighbours(int id) const {
  const Candidate c = (*this)[id];
  const int per_direction = origins_ * rotations_;
  const int direction = c.frame / per_direction, origin = (c.frame / rotations_) % origins_,
            rotation = c.frame % rotations_;
  std::vector<int> around;
  for (int step : {-1, 1}) {
    around.push_back(this->id(
        {index(direction, origin, (rotation + step + rotations_) % rotations_), c.posture, c.standoff}));
    if (c.posture + step >= 0 && c.posture + step < postures_)
      around.push_back(this->id({c.frame, c.posture + step, c.standoff}));
    if (c.standoff + step >= 0 && c.standoff + step < standoffs_)
      around.push_back(this->id({c.frame, c.posture, c.standoff + step}));
  }
  for (int o : near_origins_[direction * origins_ + origin])
    around.push_back(this->id({index(direction, o, rotation), c.posture, c.standoff}));
  return around;
}

}  // namespace graspkit::grasp
