#include "physics_scene.h"

#include "../common/error.h"
#include "../geometry/convex_hull_3d.h"
#include "../geometry/mass_properties.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace graspkit::physics {

using geometry::Vec3;
using grasp::Joint;
using grasp::JointType;
using grasp::Pose;

namespace {

// Shortest text that reads back to the same double (as the mesh writer writes coordinates), as MJCF numbers.
std::string num(double v) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
}

std::string nums(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : " ") + num(v);
  return out;
}

std::string pos_quat(const Pose& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Vec3& t = pose.translation();
  return "pos=\"" + nums({t.x(), t.y(), t.z()}) + "\" quat=\"" + nums({q.w(), q.x(), q.y(), q.z()}) + "\"";
}

// What moves a joint in the scene.
enum class Role { fixed, driven, coupled, held };

struct JointPlan {
  Role role = Role::fixed;
  double sense = 1;       // the closing sense of a driven joint
  double effort = 0;      // of a driven joint
  double multiplier = 1;  // of a coupled joint, the posture's
  double squeeze = 0;     // of a driven joint: how far past the plan it is driven (rad or m)
  double kp = 0;          // its position gain: it saturates at the effort once the finger is stopped
};

// Each joint's role: a finger's drive is driven; a mimic joint whose planned value keeps its coupling is
// coupled, one that does not (a Barrett tip past its breakaway) is driven on its own, in its leader's closing
// sense; any other movable joint (a spread) is held where the plan put it.
std::vector<JointPlan> joint_plans(const PlacedHand& placed, const PhysicsOptions& options) {
  const grasp::HandModel& hand = *placed.hand;
  const grasp::Posture& posture = hand.posture(placed.posture);
  std::vector<JointPlan> plans(hand.joints.size());
  const auto default_effort = [&](const Joint& j) {
    return j.effort > 0                     ? j.effort
           : j.type == JointType::prismatic ? options.default_force
                                            : options.default_torque;
  };
  for (const grasp::Finger& f : hand.fingers) {
    JointPlan& p = plans[f.joint];
    if (hand.joints[f.joint].mimic >= 0) continue;  // moved by the joint it follows
    p.role = Role::driven;
    // gripper3's slides are half its opening, limits and all: it closes as they shrink.
    p.sense = hand.contact_model == grasp::ContactModel::gripper3 ? -1.0 : f.closed >= f.open ? 1.0 : -1.0;
    p.effort = default_effort(hand.joints[f.joint]);
  }
  for (std::size_t k = 0; k < hand.joints.size(); ++k) {
    const Joint& j = hand.joints[k];
    JointPlan& p = plans[k];
    if (j.type == JointType::fixed) continue;
    if (j.mimic >= 0) {
      p.multiplier = j.multiplier;
      for (const auto& [index, m] : posture.multipliers)
        if (index == int(k)) p.multiplier = m;
      const double expected = p.multiplier * placed.joints[j.mimic] + j.offset;
      const JointPlan& leader = plans[j.mimic];
      if (std::abs(placed.joints[k] - expected) <= 1e-6 * (1 + std::abs(expected)) ||
          leader.role == Role::held) {
        p.role = Role::coupled;
      } else {
        p.role = Role::driven;
        p.sense = (p.multiplier >= 0 ? 1.0 : -1.0) * leader.sense;
        p.effort = j.effort > 0 ? j.effort : leader.effort > 0 ? leader.effort : default_effort(j);
      }
    } else if (p.role != Role::driven) {
      p.role = Role::held;
    }
    if (p.role == Role::driven) {
      p.squeeze = j.type == JointType::prismatic ? options.squeeze_slide : options.squeeze_angle;
      p.kp = 2 * p.effort / p.squeeze;
    }
  }
  return plans;
}

// A link covered by many proxy spheres (a URDF hand's) collides as the hulls of eight clusters of them:
// MuJoCo tests every geom of a link against every part of the object, and a few convex geoms still give a pad
// several contacts. Clusters halve the spheres at the median of their longest extent, three times; each hull
// holds its spheres but for at most a fifth of a radius between the 14 directions it samples them in.
constexpr std::size_t kMostSpheres = 16;

std::vector<geometry::TriangleMesh> sphere_cluster_hulls(std::vector<grasp::Capsule> spheres) {
  std::vector<std::vector<grasp::Capsule>> groups{std::move(spheres)};
  for (int level = 0; level < 3; ++level) {
    std::vector<std::vector<grasp::Capsule>> halves;
    for (auto& g : groups) {
      if (g.size() < 2) {
        halves.push_back(std::move(g));
        continue;
      }
      Vec3 low = g[0].a, high = g[0].a;
      for (const grasp::Capsule& c : g) low = low.cwiseMin(c.a), high = high.cwiseMax(c.a);
      int axis = 0;
      (high - low).maxCoeff(&axis);
      const auto middle = g.begin() + std::ptrdiff_t(g.size() / 2);
      std::nth_element(g.begin(), middle, g.end(), [axis](const grasp::Capsule& x, const grasp::Capsule& y) {
        return x.a[axis] < y.a[axis];
      });
      halves.emplace_back(g.begin(), middle);
      halves.emplace_back(middle, g.end());
    }
    groups = std::move(halves);
  }
  std::vector<Vec3> directions;
  for (int axis = 0; axis < 3; ++axis)
    directions.push_back(Vec3::Unit(axis)), directions.push_back(-Vec3::Unit(axis));
  for (int corner = 0; corner < 8; ++corner)
    directions.push_back(Vec3(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1).normalized());
  std::vector<geometry::TriangleMesh> hulls;
  for (const auto& g : groups) {
    std::vector<Vec3> points;
    for (const grasp::Capsule& c : g)
      for (const Vec3& d : directions) points.push_back(c.a + c.radius * d);
    geometry::TriangleMesh hull = geometry::convex_hull_3d(points);
    if (!hull.empty()) hulls.push_back(std::move(hull));
  }
  return hulls;
}

std::string mesh_asset(const std::string& name, const geometry::TriangleMesh& mesh, const Vec3& shift) {
  std::ostringstream out;
  out << "    <mesh name=\"" << name << "\" vertex=\"";
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec3 p = mesh.vertices[v] - shift;
    out << (v ? " " : "") << nums({p.x(), p.y(), p.z()});
  }
  out << "\" face=\"";
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) out << (t || c ? " " : "") << mesh.triangles[t][c];
  out << "\"/>\n";
  return out.str();
}

// Writes one hand: bodies depth-first from the palm; the movable joints' planned values in `qpos`, the
// actuators and equalities in their own streams.
class HandWriter {
 public:
  HandWriter(const PlacedHand& placed, const PhysicsOptions& options)
      : placed_(placed), hand_(*placed.hand), options_(options), plans_(joint_plans(placed, options)) {
    children_.resize(hand_.links.size());
    for (std::size_t k = 0; k < hand_.joints.size(); ++k) children_[hand_.joints[k].parent].push_back(int(k));
  }

  void write(std::ostream& assets, std::ostream& bodies, std::ostream& actuators, std::ostream& equalities,
             std::vector<double>& qpos, std::vector<double>& grasp_ctrl, std::vector<double>& release_ctrl) {
    out_ = &bodies;
    assets_ = &assets;
    bodies << "    <body name=\"" << name(hand_.links[0].name) << "\" " << pos_quat(placed_.palm) << ">\n";
    link_contents(0, 3);
    bodies << "    </body>\n";
    const grasp::Posture& posture = hand_.posture(placed_.posture);
    const std::vector<double> open = hand_.open_configuration(posture);
    for (std::size_t k = 0; k < hand_.joints.size(); ++k) {
      const Joint& j = hand_.joints[k];
      const JointPlan& p = plans_[k];
      if (p.role == Role::driven) {
        actuators << "    <position name=\"" << name(j.name) << "\" joint=\"" << name(j.name) << "\" kp=\""
                  << num(p.kp) << "\" forcelimited=\"true\" forcerange=\"" << nums({-p.effort, p.effort})
                  << "\"/>\n";
        grasp_ctrl.push_back(placed_.joints[k] + p.sense * p.squeeze);
        release_ctrl.push_back(open[k]);
      } else if (p.role == Role::coupled) {
        equalities << "    <joint joint1=\"" << name(j.name) << "\" joint2=\""
                   << name(hand_.joints[j.mimic].name) << "\" polycoef=\""
                   << nums({j.offset, p.multiplier, 0, 0, 0}) << "\"/>\n";
      } else if (p.role == Role::held) {
        equalities << "    <joint joint1=\"" << name(j.name) << "\" polycoef=\""
                   << nums({placed_.joints[k], 0, 0, 0, 0}) << "\"/>\n";
      }
    }
    for (std::size_t k = 0; k < hand_.joints.size(); ++k)
      if (hand_.joints[k].type != JointType::fixed) qpos.push_back(placed_.joints[k]);
  }

 private:
  // The scene's own names (MuJoCo's world body, the object's body and free joint) are not a hand's: a link
  // `world` (a URDF's root, fixed above an inferred palm) becomes `world_hand`.
  std::string name(const std::string& n) const {
    const std::string prefixed = placed_.prefix + n;
    return prefixed == "world" || prefixed == "object" ? prefixed + "_hand" : prefixed;
  }
  const char* geom_class() const { return placed_.soft ? "hand_soft" : "hand"; }

  void link_contents(int link, int indent) {
    std::ostream& o = *out_;
    const std::string pad(std::size_t(2 * indent), ' ');
    const grasp::Link& l = hand_.links[link];
    const bool proxies =
        l.capsules.size() > kMostSpheres &&
        std::all_of(l.capsules.begin(), l.capsules.end(), [](const grasp::Capsule& c) { return c.a == c.b; });
    if (proxies) {
      const std::vector<geometry::TriangleMesh> hulls = sphere_cluster_hulls(l.capsules);
      for (std::size_t k = 0; k < hulls.size(); ++k) {
        const std::string mesh = name(l.name) + "_hull" + std::to_string(k);
        *assets_ << mesh_asset(mesh, hulls[k], Vec3::Zero());
        o << pad << "<geom class=\"" << geom_class() << "\" type=\"mesh\" mesh=\"" << mesh << "\"/>\n";
      }
    }
    for (const grasp::Capsule& c : proxies ? std::vector<grasp::Capsule>{} : l.capsules) {
      if ((c.a - c.b).norm() > 1e-9)
        o << pad << "<geom class=\"" << geom_class() << "\" type=\"capsule\" size=\"" << num(c.radius)
          << "\" fromto=\"" << nums({c.a.x(), c.a.y(), c.a.z(), c.b.x(), c.b.y(), c.b.z()}) << "\"/>\n";
      else
        o << pad << "<geom class=\"" << geom_class() << "\" type=\"sphere\" size=\"" << num(c.radius)
          << "\" pos=\"" << nums({c.a.x(), c.a.y(), c.a.z()}) << "\"/>\n";
    }
    if (l.capsules.empty())
      o << pad << "<inertial pos=\"0 0 0\" mass=\"0.001\" diaginertia=\"1e-8 1e-8 1e-8\"/>\n";
    for (int k : children_[link]) {
      const Joint& j = hand_.joints[k];
      o << pad << "<body name=\"" << name(hand_.links[j.child].name) << "\" " << pos_quat(j.origin) << ">\n";
      if (j.type != JointType::fixed) joint(k, pad + "  ");
      link_contents(j.child, indent + 1);
      o << pad << "</body>\n";
    }
  }

  // A driven joint gets the inertia that keeps its stiff drive stable at the time step (the drive's period at
  // least 20 steps) and critical damping; the others a little damping.
  void joint(int k, const std::string& pad) {
    const Joint& j = hand_.joints[k];
    const JointPlan& p = plans_[k];
    double armature = 1e-4, damping = 0.01;
    if (p.role == Role::driven) {
      const double period = 20 * options_.timestep;
      armature = p.kp * std::pow(period / (2 * M_PI), 2);
      damping = 2 * std::sqrt(p.kp * armature);
    }
    *out_ << pad << "<joint name=\"" << name(j.name) << "\" type=\""
          << (j.type == JointType::prismatic ? "slide" : "hinge") << "\" axis=\""
          << nums({j.axis.x(), j.axis.y(), j.axis.z()}) << "\" limited=\"true\" range=\""
          << nums({j.lower, j.upper}) << "\" armature=\"" << num(armature) << "\" damping=\"" << num(damping)
          << "\"/>\n";
  }

  const PlacedHand& placed_;
  const grasp::HandModel& hand_;
  const PhysicsOptions& options_;
  std::vector<JointPlan> plans_;
  std::vector<std::vector<int>> children_;
  std::ostream* out_ = nullptr;
  std::ostream* assets_ = nullptr;
};

void write_object(std::ostream& assets, std::ostream& body, const ObjectBody& object) {
  for (std::size_t k = 0; k < object.parts.size(); ++k)
    assets << mesh_asset("part" + std::to_string(k), object.parts[k], object.center);
  const Eigen::Matrix3d& I = object.inertia;
  body << "    <body name=\"object\" pos=\""
       << nums({object.center.x(), object.center.y(), object.center.z()}) << "\">\n"
       << "      <freejoint name=\"object\"/>\n"
       << "      <inertial pos=\"0 0 0\" mass=\"" << num(object.mass) << "\" fullinertia=\""
       << nums({I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)}) << "\"/>\n";
  for (std::size_t k = 0; k < object.parts.size(); ++k)
    body << "      <geom class=\"object\" type=\"mesh\" mesh=\"part" << k << "\"/>\n";
  body << "    </body>\n";
}

std::string key(const char* name, const std::vector<double>& qpos, const std::vector<double>& ctrl) {
  std::string q, c;
  for (double v : qpos) q += (q.empty() ? "" : " ") + num(v);
  for (double v : ctrl) c += (c.empty() ? "" : " ") + num(v);
  return std::string("    <key name=\"") + name + "\" qpos=\"" + q + "\"" +
         (ctrl.empty() ? "" : " ctrl=\"" + c + "\"") + "/>\n";
}

}  // namespace

ObjectBody object_body(const geometry::TriangleMesh& solid, const decomposition::ConvexDecomposition& parts,
                       double density) {
  if (!(density > 0) || !std::isfinite(density))
    throw Error("the density must be a positive number (kg/m^3)");
  const geometry::MassProperties mass = geometry::mass_properties(solid);
  if (!(mass.volume > 0))
    throw Error("the object encloses no positive volume: it must be a closed, outward solid");
  if (parts.parts.empty()) throw Error("the object's convex decomposition has no part");
  ObjectBody out;
  for (const decomposition::ConvexPart& p : parts.parts) out.parts.push_back(p.hull);
  out.mass = density * mass.volume;
  out.center = mass.center_of_mass;
  out.inertia = density * mass.inertia;
  out.concavity = parts.max_concavity;
  return out;
}

Scene physics_scene(const ObjectBody& object, const std::vector<PlacedHand>& hands,
                    const PhysicsOptions& options, bool release) {
  std::ostringstream assets, bodies, actuators, equalities;
  write_object(assets, bodies, object);
  Scene scene;
  std::vector<double> qpos = {object.center.x(), object.center.y(), object.center.z(), 1, 0, 0, 0};
  for (std::size_t h = 0; h < hands.size(); ++h) {
    std::vector<double> grasp_ctrl, release_ctrl;
    HandWriter(hands[h], options)
        .write(assets, bodies, actuators, equalities, qpos, grasp_ctrl, release_ctrl);
    scene.grasp_ctrl.insert(scene.grasp_ctrl.end(), grasp_ctrl.begin(), grasp_ctrl.end());
    const std::vector<double>& after = release && h == 0 ? release_ctrl : grasp_ctrl;
    scene.release_ctrl.insert(scene.release_ctrl.end(), after.begin(), after.end());
  }
  std::ostringstream xml;
  // Contact settings that give the same verdicts in MuJoCo 2.2 and 3.x (SPEC §15): a stiff contact, a hard
  // impedance and enough no-slip iterations that a held object does not creep.
  xml << "<mujoco model=\"graspkit physics test\">\n"
      << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
      << "  <option timestep=\"" << num(options.timestep) << "\" gravity=\"0 0 0\" cone=\"elliptic\" "
      << "noslip_iterations=\"10\"/>\n"
      << "  <size njmax=\"1000\" nconmax=\"400\"/>\n"
      << "  <default>\n"
      << "    <geom solref=\"0.004 1\" solimp=\"0.95 0.99 0.001\" friction=\""
      << nums({options.mu, options.torsion, 0.0001}) << "\"/>\n"
      << "    <equality solref=\"0.004 1\" solimp=\"0.95 0.99 0.001\"/>\n"
      << "    <default class=\"object\"><geom contype=\"1\" conaffinity=\"2\" condim=\"3\"/></default>\n"
      << "    <default class=\"hand\"><geom contype=\"2\" conaffinity=\"1\" condim=\"3\" "
         "density=\"1000\"/></default>\n"
      << "    <default class=\"hand_soft\"><geom contype=\"2\" conaffinity=\"1\" condim=\"4\" "
         "density=\"1000\"/></default>\n"
      << "  </default>\n"
      << "  <asset>\n"
      << assets.str() << "  </asset>\n"
      << "  <worldbody>\n"
      << bodies.str() << "  </worldbody>\n";
  if (!equalities.str().empty()) xml << "  <equality>\n" << equalities.str() << "  </equality>\n";
  if (!actuators.str().empty()) xml << "  <actuator>\n" << actuators.str() << "  </actuator>\n";
  xml << "  <keyframe>\n" << key("grasp", qpos, scene.grasp_ctrl);
  if (release) xml << key("release", qpos, scene.release_ctrl);
  xml << "  </keyframe>\n</mujoco>\n";
  scene.xml = xml.str();
  return scene;
}

}  // namespace graspkit::physics
