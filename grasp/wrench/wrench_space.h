// The grasp wrench space of point contacts with Coulomb friction (paper §III.A, SPEC §4), hard or soft
// (torsional friction about the normal, SPEC §14): friction cones, contact wrenches, the exact force-closure
// decision and the Ferrari–Canny quality ε.
#pragma once

#include "../../geometry/convex_hull_6d.h"
#include "../../geometry/triangle_mesh.h"

#include <optional>
#include <string>
#include <vector>

namespace graspkit::grasp {

using geometry::Vec3;
using Wrench = geometry::Point6;  // [force; torque / ρ]

/// A point contact on the object's surface. `normal` is the outward surface normal; the finger pushes along
/// its opposite. A soft contact (torsion γ > 0, metres) also resists a torque about the normal of up to γ
/// times its normal force (a pad, a rubber fingertip); a hard one (γ = 0) does not. SPEC §14's torsional
/// friction coefficient γ of a soft contact unless one is given (metres).
constexpr double kDefaultTorsion = 0.005;

struct Contact {
  Vec3 position = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  double torsion = 0;
  bool soft() const { return torsion > 0; }
};

enum class WrenchNorm {
  l1,    // the hull of all contacts' cone edges (Ferrari & Canny's Q1): the sum of normal forces is 1
  linf,  // the Minkowski sum of the contacts' cones: every normal force up to 1 ((m+1)^k points; small
         // grasps)
};

struct WrenchSpaceOptions {
  double mu = 0.5;             // Coulomb friction coefficient
  int cone_edges = 8;          // edges of the linearised friction cone
  Vec3 center = Vec3::Zero();  // torque reference: the object's centre of mass
  double torque_scale = 1.0;  // ρ: torques are divided by it (SPEC: the largest distance from c to a vertex)
  WrenchNorm norm = WrenchNorm::l1;
};

enum class GraspStatus { ok, not_force_closure, degenerate, no_contacts };
std::string to_string(GraspStatus status);

struct GraspQuality {
  GraspStatus status = GraspStatus::no_contacts;
  bool force_closure = false;
  double epsilon = 0.0;  // distance from the origin to the nearest facet; 0 unless force closure
  double volume = 0.0;   // of the grasp wrench space (0 when degenerate)
};

/// The most edge wrenches (contacts × cone edges, and two more per soft contact) a grasp may have. The exact
/// 6D hull of n wrenches in general position has up to O(n³) facets: 1,024 take about 3 s, 2,400 about 15 s,
/// 8,000 exhaust memory. Real grasps are far below (a parallel jaw's pads bring tens of contacts); more is a
/// mistake, not a grasp.
constexpr std::size_t kMaxWrenches = 1024;

/// How many edge wrenches the contacts make (contact_wrenches refuses more than kMaxWrenches).
std::size_t edge_wrench_count(const std::vector<Contact>& contacts, const WrenchSpaceOptions& options);

/// The SPEC §4 defaults for an object: centre = its centre of mass, torque scale = the largest distance from
/// it to a vertex.
WrenchSpaceOptions default_wrench_options(const geometry::TriangleMesh& object, const Vec3& center_of_mass);

/// The edge wrenches of every contact: f_j = n + μ (cos θ_j t1 + sin θ_j t2), θ_j = 2πj/m, n the unit inward
/// normal, w = [f, (p − c) × f / ρ]; after a soft contact's m edges its two torsion wrenches
/// [n, ((p − c) × n ± γ n) / ρ]. Throws graspkit::Error for a zero or non-finite normal, a negative or
/// non-finite torsion, more than kMaxWrenches edge wrenches or bad options.
std::vector<Wrench> contact_wrenches(const std::vector<Contact>& contacts, const WrenchSpaceOptions& options);
/// The same into `out` (its memory reused).
void contact_wrenches(const std::vector<Contact>& contacts, const WrenchSpaceOptions& options,
                      std::vector<Wrench>& out);

/// Evaluates grasps one after another, keeping its memory between calls (cheap to call millions of times).
/// No global state: one evaluator per thread.
class WrenchSpaceEvaluator {
 public:
  /// Status, ε and hull volume. Without `volume` only as much of the hull is built as decides the origin and
  /// ε (ConvexHull6::compute_around_origin), and GraspQuality::volume is left 0: what a planner ranking
  /// thousands of candidates needs.
  GraspQuality evaluate(const std::vector<Contact>& contacts, const WrenchSpaceOptions& options,
                        bool volume = true);
  /// evaluate(contacts, options, false), unless ε turns out on the way to be at most `threshold` (the grasp
  /// cannot beat it: a ranking full of better ones): then nullopt, and less of the hull was built. A
  /// threshold of −∞ never gives up.
  std::optional<GraspQuality> evaluate_above(const std::vector<Contact>& contacts,
                                             const WrenchSpaceOptions& options, double threshold);
  /// Whether ε is certainly at most `threshold`, cheaply (no hull): ε <= max over the edge wrenches w of u·w
  /// for every unit u, so some u of `directions` (unit vectors) along which no wrench reaches beyond the
  /// threshold decides it. Without contacts ε is 0.
  bool epsilon_at_most(const std::vector<Contact>& contacts, const WrenchSpaceOptions& options,
                       const std::vector<Wrench>& directions, double threshold);
  /// After a force-closure evaluate(): the unit outward normal of the facet nearest the origin.
  Wrench weakest_direction() const { return hull_.nearest_facet_direction(); }

 private:
  std::optional<GraspQuality> evaluate(const std::vector<Contact>& contacts,
                                       const WrenchSpaceOptions& options, bool volume, double give_up_at);
  std::vector<Wrench> wrenches_, sums_;
  geometry::ConvexHull6 hull_;
};

/// One-off form of WrenchSpaceEvaluator::evaluate.
GraspQuality grasp_quality(const std::vector<Contact>& contacts, const WrenchSpaceOptions& options);

}  // namespace graspkit::grasp
