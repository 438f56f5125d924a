#include "urdf_import.h"

#include "../../common/error.h"
#include "../../geometry/primitives.h"
#include "../../io/mesh_reader.h"
#include "detail/description_json.h"
#include "detail/hand_description.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

namespace graspkit::grasp {
namespace {

namespace fs = std::filesystem;
using detail::json;
using geometry::TriangleMesh;

constexpr std::size_t kMaxUrdfBytes = std::size_t(64) << 20;

struct UrdfSpec {
  fs::path file;
  std::string link;  // the subtree's root; empty: the tree's
};

UrdfSpec split_spec(const std::string& spec) {
  const std::size_t hash = spec.rfind('#');
  if (hash != std::string::npos && spec.compare(0, hash, spec, 0, hash) == 0 && hash >= 5 &&
      spec.compare(hash - 5, 5, ".urdf") == 0)
    return {spec.substr(0, hash), spec.substr(hash + 1)};
  return {spec, ""};
}

// urdfdom reports its errors through console_bridge; they become the message of one Error.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_.empty()) first_ = text;
  }
  const std::string& first() const { return first_; }

 private:
  std::string first_;
};

// urdfdom keeps a link alive through its own child list when a joint makes it its own ancestor (it then leaks
// the model, and refuses it or not depending on the loop), so the joint tree is checked before urdfdom sees
// the file. Elements urdfdom would refuse anyway (a joint without its links) are left to its own message.
void check_joint_tree(const std::string& xml, const fs::path& file) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.Error() ? nullptr : doc.FirstChildElement("robot");
  if (!robot) return;
  std::map<std::string, std::string> parent_of;  // child link -> parent link
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    const TiXmlElement* parent = joint->FirstChildElement("parent");
    const TiXmlElement* child = joint->FirstChildElement("child");
    const char* parent_link = parent ? parent->Attribute("link") : nullptr;
    const char* child_link = child ? child->Attribute("link") : nullptr;
    if (!parent_link || !child_link) continue;
    const char* name = joint->Attribute("name");
    const std::string what = file.string() + ": not a valid URDF (joint '" + (name ? name : "") + "' ";
    if (std::string(parent_link) == child_link)
      throw Error(what + "makes link '" + child_link + "' its own parent)");
    if (!parent_of.emplace(child_link, parent_link).second)
      throw Error(what + "gives link '" + child_link + "' a second parent)");
  }
  for (const auto& [link, parent] : parent_of) {
    std::set<std::string> seen{link};
    for (auto up = parent_of.find(parent); up != parent_of.end(); up = parent_of.find(up->second))
      if (!seen.insert(up->first).second)
        throw Error(file.string() + ": not a valid URDF (its joints make a loop through link '" + link +
                    "')");
  }
}

urdf::ModelInterfaceSharedPtr parse_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open for reading");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (bytes.str().size() > kMaxUrdfBytes)
    throw Error(file.string() + ": larger than 64 MB, not a robot description");
  check_joint_tree(bytes.str(), file);
  static std::mutex log_mutex;  // console_bridge's handler is global
  const std::lock_guard<std::mutex> lock(log_mutex);
  CapturedLog log;
  console_bridge::useOutputHandler(&log);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(bytes.str());
  } catch (const std::exception& e) {
    console_bridge::restorePreviousOutputHandler();
    throw Error(file.string() + ": not a valid URDF (" + e.what() + ")");
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model)
    throw Error(file.string() + ": not a valid URDF (" +
                (log.first().empty() ? "urdfdom refused it" : log.first()) + ")");
  return model;
}

Vec3 vec(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

Pose pose_of(const urdf::Pose& p, const std::string& what) {
  const Vec3 t = vec(p.position);
  const Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  if (!t.allFinite() || !q.coeffs().allFinite() || !(q.norm() > 0.5))
    throw Error(what + ": its origin is not finite");
  Pose out = Pose::Identity();
  out.linear() = q.normalized().toRotationMatrix();
  out.translation() = t;
  return out;
}

// --- geometry: what a link looks like (visual) and what it collides by (collision), in its frame ---

void append(TriangleMesh& to, const TriangleMesh& from, const Pose& pose) {
  const auto base = std::int32_t(to.vertices.size());
  for (const Vec3& v : from.vertices) to.vertices.push_back(pose * v);
  for (const auto& t : from.triangles) to.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

class GeometryReader {
 public:
  GeometryReader(fs::path dir, std::vector<std::string> package_paths, std::string file)
      : dir_(std::move(dir)), package_paths_(std::move(package_paths)), file_(std::move(file)) {}

  // One <visual> or <collision> element's shape in its own frame (the element's origin not applied).
  TriangleMesh shape(const urdf::GeometrySharedPtr& g, const std::string& what) {
    if (!g) throw Error(what + " has no geometry");
    const auto positive = [&](double v, const char* name) {
      if (!(v > 0) || !std::isfinite(v)) throw Error(what + ": its " + name + " must be a positive number");
      return v;
    };
    switch (g->type) {
      case urdf::Geometry::BOX: {
        const Vec3 size = vec(std::static_pointer_cast<urdf::Box>(g)->dim);
        for (int k = 0; k < 3; ++k) positive(size[k], "box size");
        return geometry::box_mesh(size);
      }
      case urdf::Geometry::CYLINDER: {
        const auto c = std::static_pointer_cast<urdf::Cylinder>(g);
        return geometry::cylinder_mesh(positive(c->radius, "radius"), positive(c->length, "length"));
      }
      case urdf::Geometry::SPHERE:
        return geometry::sphere_mesh(positive(std::static_pointer_cast<urdf::Sphere>(g)->radius, "radius"));
      case urdf::Geometry::MESH: {
        const auto m = std::static_pointer_cast<urdf::Mesh>(g);
        const Vec3 scale = vec(m->scale);
        if (!scale.allFinite() || (scale.array() == 0).any())
          throw Error(what + ": its mesh scale must be finite and non-zero");
        TriangleMesh mesh = load(resolve(m->filename, what), what);
        for (Vec3& v : mesh.vertices) v = v.cwiseProduct(scale);
        if (scale.prod() < 0)
          for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
        return mesh;
      }
    }
    throw Error(what + ": unknown geometry");
  }

  /// Whether a mesh file name resolves to a file.
  bool readable(const std::string& name) const {
    try {
      return fs::is_regular_file(resolve(name, ""));
    } catch (const Error&) {
      return false;
    }
  }

 private:
  fs::path resolve(const std::string& name, const std::string& what) const {
    if (name.rfind("file://", 0) == 0) return name.substr(7);
    if (name.rfind("package://", 0) == 0) {
      const std::string rest = name.substr(10);
      const std::size_t slash = rest.find('/');
      const std::string package = rest.substr(0, slash),
                        inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
      for (const std::string& d : package_paths_)
        for (const fs::path& candidate : {fs::path(d) / package / inside, fs::path(d) / inside})
          if (fs::exists(candidate)) return candidate;
      throw Error(what + ": " + name + " is in no --package-path" +
                  (package_paths_.empty() ? " (none given)" : ""));
    }
    return dir_ / name;
  }

  TriangleMesh load(const fs::path& path, const std::string& what) {
    const std::string key = path.lexically_normal().string();
    auto it = cache_.find(key);
    if (it == cache_.end()) {
      if (!fs::is_regular_file(path)) throw Error(what + ": " + key + " is not a file");
      try {
        it = cache_.emplace(key, io::read_mesh(key).mesh).first;
      } catch (const Error& e) {
        throw Error(what + ": " + e.what());
      }
    }
    return it->second;
  }

  fs::path dir_;
  std::vector<std::string> package_paths_;
  std::string file_;
  std::map<std::string, TriangleMesh> cache_;
};

struct LinkShapes {
  TriangleMesh visual, collision;  // in the link frame
};

// A link's shapes. A visual mesh file that is missing (a description published without its visual meshes) is
// drawn as the link's collision geometry, with a warning, when the link has any; a missing collision mesh, or
// a visual one on a link with nothing else, is an error.
LinkShapes link_shapes(const urdf::Link& link, GeometryReader& reader, const std::string& file,
                       std::vector<std::string>& warnings) {
  LinkShapes out;
  const std::string what = file + ": link " + link.name;
  for (const auto& c : link.collision_array)
    if (c)
      append(out.collision, reader.shape(c->geometry, what + " (collision)"),
             pose_of(c->origin, what + " (collision)"));
  bool missing = false;
  for (const auto& v : link.visual_array) {
    if (!v) continue;
    if (!out.collision.empty() && v->geometry && v->geometry->type == urdf::Geometry::MESH &&
        !reader.readable(std::static_pointer_cast<urdf::Mesh>(v->geometry)->filename)) {
      if (!missing)
        warnings.push_back(what + ": its visual mesh " +
                           std::static_pointer_cast<urdf::Mesh>(v->geometry)->filename +
                           " is missing; drawn as its collision geometry");
      missing = true;
      continue;
    }
    append(out.visual, reader.shape(v->geometry, what + " (visual)"), pose_of(v->origin, what + " (visual)"));
  }
  if (out.visual.empty() || missing) out.visual = out.collision;
  return out;
}

// Rows of one triangle's samples (see surface_samples): each parallel to its longest edge p0p1, `rows` + 1 of
// them from p0p1 to the apex p2, and the points along each.
struct SampleRows {
  Vec3 p0, p1, p2;
  double rows = 0;  // a double: a huge or degenerate triangle's count is only ever compared
  double points(double spacing, int row) const {
    return std::ceil((1 - row / rows) * (p1 - p0).norm() / spacing) + 1;
  }
};

SampleRows sample_rows(const Vec3& a, const Vec3& b, const Vec3& c, double spacing) {
  const double ab = (b - a).norm(), bc = (c - b).norm(), ca = (a - c).norm();
  SampleRows r = ab >= bc && ab >= ca ? SampleRows{a, b, c}
                 : bc >= ca           ? SampleRows{b, c, a}
                                      : SampleRows{c, a, b};
  const double base = (r.p1 - r.p0).norm();
  const double height = base > 0 ? (r.p1 - r.p0).cross(r.p2 - r.p0).norm() / base : 0;
  r.rows = std::max(1.0, std::ceil(2 * height / spacing));
  return r;
}

// The most surface samples of one link's shape (a real hand's take a few million in all; a 10 m box,
// billions): the time of an import, now that they are visited rather than kept; fewer under a fuzzing build
// (CMakeLists.txt).
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
constexpr double kMaxSamples = 2e5;
#else
constexpr double kMaxSamples = 2e7;
#endif

// Points on a mesh's faces such that every point of a face is within spacing/√2 of one: on rows parallel to
// each triangle's longest edge at most spacing/2 apart, spacing apart along them. The angles at the longest
// edge are acute, so a point's foot on the row below it lies on that row, within spacing/2 across and
// spacing/2 along of a sample. The count goes with the area (4·area/spacing² and the rows' ends), also for
// slivers.
template <class Visit>
void surface_samples(const TriangleMesh& mesh, double spacing, const std::string& what, Visit visit) {
  std::vector<SampleRows> triangles;
  triangles.reserve(mesh.triangles.size());
  double total = 0;
  for (const auto& t : mesh.triangles) {
    triangles.push_back(sample_rows(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]], spacing));
    total += (triangles.back().rows + 1) * triangles.back().points(spacing, 0);
  }
  if (!std::isfinite(total)) throw Error(what + ": its geometry has a non-finite coordinate");
  if (total > kMaxSamples)
    throw Error(what + ": its geometry needs more than " + std::to_string(long(kMaxSamples)) +
                " surface samples " + std::to_string(spacing * 1e3) + " mm apart (is it a hand, in metres?)");
  for (const SampleRows& r : triangles) {
    for (int row = 0; row <= int(r.rows); ++row) {
      const double f = row / r.rows;
      const Vec3 from = r.p0 + f * (r.p2 - r.p0), to = r.p1 + f * (r.p2 - r.p1);
      const int n = int(r.points(spacing, row)) - 1;
      for (int k = 0; k <= n; ++k) visit(n ? Vec3(from + (double(k) / n) * (to - from)) : from);
    }
  }
}

// A hand link's collision proxies: one sphere around each cell of a grid of side `cell` that the surface of
// its geometry passes through. Each sphere holds its whole cell, and a sample's cell holds every surface
// point within a quarter cell of it, so the spheres cover the surface and stand out of it by less than 0.6
// cells.
void cover_with_cells(Link& link, const std::vector<const TriangleMesh*>& shapes, double cell) {
  // The cells of the samples, sorted and made unique (a set's insertions took half the import); a row's next
  // sample is mostly in the cell of the one before.
  std::vector<std::array<long, 3>> cells;
  for (const TriangleMesh* shape : shapes)
    surface_samples(*shape, cell / 4, "link '" + link.name + "'", [&](const Vec3& p) {
      const Vec3 q = p / cell;
      if (!q.allFinite() || q.cwiseAbs().maxCoeff() > 1e9) return;
      const std::array<long, 3> key{long(std::floor(q.x())), long(std::floor(q.y())),
                                    long(std::floor(q.z()))};
      if (cells.empty() || cells.back() != key) cells.push_back(key);
    });
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  const double radius = cell * (std::sqrt(3.0) / 2 + std::sqrt(2.0) / 8);
  link.spheres.clear();
  link.capsules.clear();
  for (const auto& c : cells) {
    const Vec3 centre = cell * (Vec3(double(c[0]), double(c[1]), double(c[2])) + Vec3::Constant(0.5));
    link.spheres.push_back({centre, radius});
    link.capsules.push_back({centre, centre, radius});
  }
  link.tree = sphere_tree(link.spheres);
}

// An arm link's collision proxy: the capsule along its points' principal axis that holds them all.
Capsule enclosing_capsule(const std::vector<Vec3>& points) {
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) mean += p;
  mean /= double(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Vec3 axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(2);
  double radius = 0;
  for (const Vec3& p : points) {
    const Vec3 d = p - mean;
    radius = std::max(radius, (d - d.dot(axis) * axis).norm());
  }
  radius = std::max(radius, 1e-4);
  // The segment's ends: a point beyond an end must lie in that end's cap.
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const Vec3& p : points) {
    const Vec3 d = p - mean;
    const double t = d.dot(axis), r = (d - t * axis).norm(),
                 cap = std::sqrt(std::max(0.0, radius * radius - r * r));
    low = std::min(low, t + cap);
    high = std::max(high, t - cap);
  }
  if (low > high) {  // a ball does: the one about the middle that reaches every point
    const Vec3 centre = mean + 0.5 * (low + high) * axis;
    double reach = 0;
    for (const Vec3& p : points) reach = std::max(reach, (p - centre).norm());
    return {centre, centre, reach};
  }
  return {mean + low * axis, mean + high * axis, radius};
}

// --- the kinematic tree of a (sub)tree ---

struct ImportedTree {
  KinematicTree tree;
  std::vector<LinkShapes> shapes;     // per link
  std::vector<std::string> mimic_of;  // per joint: the URDF's mimic master, resolved after all joints exist
  std::vector<std::string> warnings;  // what link_shapes let pass
};

void add_subtree(const urdf::Link& link, int parent_joint_parent, const urdf::Joint* via,
                 GeometryReader& reader, const std::set<std::string>* keep, ImportedTree& out,
                 const std::string& file) {
  Link l;
  l.name = link.name;
  out.tree.links.push_back(std::move(l));
  out.shapes.push_back(link_shapes(link, reader, file, out.warnings));
  const int index = int(out.tree.links.size()) - 1;
  if (via) {
    const std::string what = file + ": joint " + via->name;
    Joint j;
    j.name = via->name;
    j.parent = parent_joint_parent;
    j.child = index;
    j.origin = pose_of(via->parent_to_joint_origin_transform, what);
    switch (via->type) {
      case urdf::Joint::REVOLUTE:
        j.type = JointType::revolute;
        break;
      case urdf::Joint::CONTINUOUS:
        j.type = JointType::revolute, j.continuous = true;
        break;
      case urdf::Joint::PRISMATIC:
        j.type = JointType::prismatic;
        break;
      case urdf::Joint::FIXED:
        j.type = JointType::fixed;
        break;
      default:
        throw Error(what + ": floating and planar joints are not supported in a hand or an arm");
    }
    if (j.type != JointType::fixed) {
      j.axis = vec(via->axis);
      if (!j.axis.allFinite() || !(j.axis.norm() > 0)) throw Error(what + " has a zero or non-finite axis");
      j.axis.normalize();
      if (j.continuous) {
        j.lower = -2 * M_PI, j.upper = 2 * M_PI;
      } else {
        if (!via->limits) throw Error(what + " has no <limit>");
        j.lower = via->limits->lower, j.upper = via->limits->upper;
        if (std::isfinite(via->limits->effort) && via->limits->effort > 0) j.effort = via->limits->effort;
        if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || !(j.lower <= j.upper))
          throw Error(what + ": its limits must be finite with lower <= upper");
      }
    }
    std::string master;
    if (via->mimic && j.type != JointType::fixed) {
      master = via->mimic->joint_name;
      j.multiplier = via->mimic->multiplier, j.offset = via->mimic->offset;
      if (!std::isfinite(j.multiplier) || !std::isfinite(j.offset))
        throw Error(what + ": its mimic is not finite");
    }
    out.tree.joints.push_back(j);
    out.mimic_of.push_back(master);
  }
  // Children in urdfdom's order of their joints (by name: deterministic).
  for (std::size_t k = 0; k < link.child_joints.size(); ++k) {
    const auto& joint = link.child_joints[k];
    if (!joint || (keep && !keep->count(joint->child_link_name))) continue;
    const urdf::Link* target = nullptr;  // urdfdom keeps child_links parallel to child_joints
    if (k < link.child_links.size() && link.child_links[k] &&
        link.child_links[k]->name == joint->child_link_name)
      target = link.child_links[k].get();
    if (!target)
      throw Error(file + ": joint " + joint->name + " names a missing child link " + joint->child_link_name);
    add_subtree(*target, index, joint.get(), reader, keep, out, file);
  }
}

// Mimic masters as joint indices; a master outside the (sub)tree, or a cycle, is refused.
void resolve_mimics(ImportedTree& t, const std::string& file) {
  for (std::size_t k = 0; k < t.tree.joints.size(); ++k) {
    if (t.mimic_of[k].empty()) continue;
    Joint& j = t.tree.joints[k];
    j.mimic = t.tree.joint_index(t.mimic_of[k]);
    if (j.mimic < 0)
      throw Error(file + ": joint " + j.name + " mimics " + t.mimic_of[k] +
                  ", which is not a moving joint of this (sub)tree");
    if (t.tree.joints[j.mimic].type == JointType::fixed)
      throw Error(file + ": joint " + j.name + " mimics a fixed joint");
    if (t.tree.joints[j.mimic].type != j.type)
      throw Error(file + ": joint " + j.name + " mimics a joint of another type");
  }
  if (const int k = t.tree.mimic_cycle(); k >= 0)
    throw Error(file + ": the mimic joints of " + t.tree.joints[k].name + " form a cycle");
  // A mimic joint's own limits that its coupling cannot reach (the master's range carries it over [a, b],
  // which meets its limits in a point or not at all: a URDF's limits copied from the other side without the
  // sign of the multiplier) would hold the drive still; such a joint takes [a, b], with a warning. Limits
  // that cut into [a, b] are the joint's stops and stay. Masters first: one that follows another is
  // reconciled before the joints that follow it.
  std::vector<char> done(t.tree.joints.size(), 0);
  for (std::size_t pass = 0; pass < t.tree.joints.size(); ++pass)
    for (std::size_t k = 0; k < t.tree.joints.size(); ++k) {
      Joint& j = t.tree.joints[k];
      if (done[k] || j.mimic < 0 || (t.tree.joints[j.mimic].mimic >= 0 && !done[j.mimic])) continue;
      done[k] = 1;
      const Joint& master = t.tree.joints[j.mimic];
      const double a = std::min(j.multiplier * master.lower, j.multiplier * master.upper) + j.offset,
                   b = std::max(j.multiplier * master.lower, j.multiplier * master.upper) + j.offset;
      if (!(b > a) || std::min(b, j.upper) - std::max(a, j.lower) >= 0.01 * (b - a)) continue;
      std::ostringstream note;
      note << file << ": joint " << j.name << " mimics " << master.name << " over [" << a << ", " << b
           << "], outside its own limits [" << j.lower << ", " << j.upper << "]: it takes [" << a << ", " << b
           << "]";
      t.warnings.push_back(note.str());
      j.lower = a, j.upper = b;
    }
}

ImportedTree import_tree(const urdf::ModelInterface& model, const std::string& root, GeometryReader& reader,
                         const std::set<std::string>* keep, const std::string& file) {
  const urdf::LinkConstSharedPtr start = root.empty() ? model.getRoot() : model.getLink(root);
  if (!start) throw Error(file + ": no link named " + root);
  ImportedTree t;
  add_subtree(*start, -1, nullptr, reader, keep, t, file);
  resolve_mimics(t, file);
  return t;
}

// --- the palm of a URDF that names none: where the chains branch into fingers ---

bool moving(const urdf::Joint& j) { return j.type != urdf::Joint::FIXED; }

// Whether a finger lies in the subtree of `link`: a link with collision geometry that a joint moves.
bool holds_a_finger(const urdf::Link& link, bool moved) {
  if (moved && !link.collision_array.empty()) return true;
  for (std::size_t k = 0; k < link.child_joints.size() && k < link.child_links.size(); ++k)
    if (link.child_joints[k] && link.child_links[k] &&
        holds_a_finger(*link.child_links[k], moved || moving(*link.child_joints[k])))
      return true;
  return false;
}

// From the root down while a single child holds fingers, to the first link from which two or more do, then up
// to the first link of the rigid body it is part of (a Shadow hand's palm below its forearm and wrist); the
// root when the fingers never branch or only fixed joints lie above them.
const urdf::Link& inferred_palm(const urdf::ModelInterface& model) {
  const urdf::Link& root = *model.getRoot();
  for (const urdf::Link* at = &root;;) {
    std::vector<const urdf::Link*> branches;
    for (std::size_t k = 0; k < at->child_joints.size() && k < at->child_links.size(); ++k)
      if (at->child_joints[k] && at->child_links[k] &&
          holds_a_finger(*at->child_links[k], moving(*at->child_joints[k])))
        branches.push_back(at->child_links[k].get());
    if (branches.empty()) return root;
    if (branches.size() == 1) {
      at = branches.front();
      continue;
    }
    while (at->parent_joint && !moving(*at->parent_joint) && at->getParent()) at = at->getParent().get();
    return *at;
  }
}

// The links between the root and an inferred palm (a forearm, a wrist) stay where they are at zero, fixed to
// the palm: the hand collides by them, and their joints do not move in a grasp.
void attach_ancestors(const urdf::Link& palm, GeometryReader& reader, ImportedTree& t,
                      const std::string& file) {
  Pose palm_from_link = Pose::Identity();
  for (const urdf::Link* at = &palm; at->getParent(); at = at->getParent().get()) {
    const urdf::Joint& up = *at->parent_joint;
    palm_from_link =
        palm_from_link * pose_of(up.parent_to_joint_origin_transform, file + ": joint " + up.name).inverse();
    const urdf::Link& above = *at->getParent();
    Link l;
    l.name = above.name;
    t.tree.links.push_back(std::move(l));
    t.shapes.push_back(link_shapes(above, reader, file, t.warnings));
    Joint j;
    j.name = up.name;
    j.type = JointType::fixed;
    j.parent = 0;
    j.child = int(t.tree.links.size()) - 1;
    j.origin = palm_from_link;
    t.tree.joints.push_back(j);
    t.mimic_of.emplace_back();
  }
}

json read_sidecar(const fs::path& urdf_file, const std::string& given, std::string& used) {
  fs::path sidecar = given;
  if (given.empty()) {
    sidecar = urdf_file.string() + ".json";
    if (!fs::exists(sidecar)) return json::object();
  }
  used = sidecar.string();
  json j = detail::read_description(sidecar);
  if (!j.is_object()) throw Error(used + ": a URDF sidecar is a JSON object");
  return j;
}

// --- inference: fingers, closing senses, approach, postures ---

struct Chain {
  int leaf = -1;
  std::vector<int> joints;  // palm to leaf
};

// Where a finger's tip is: the centre of the proxies of the last of `links` (palm to tip) that has any.
Vec3 tip_point(const KinematicTree& tree, const std::vector<int>& links, const std::vector<Pose>& poses) {
  for (auto it = links.rbegin(); it != links.rend(); ++it) {
    const Link& link = tree.links[*it];
    if (link.spheres.empty()) continue;
    Vec3 sum = Vec3::Zero();
    for (const Sphere& s : link.spheres) sum += poses[*it] * s.center;
    return sum / double(link.spheres.size());
  }
  return links.empty() ? Vec3::Zero() : Vec3(poses[links.back()].translation());
}

Vec3 fingertip(const KinematicTree& tree, const std::vector<int>& links, const std::vector<double>& values) {
  return tip_point(tree, links, tree.link_poses(Pose::Identity(), values));
}

std::vector<double> zero_values(const KinematicTree& tree) {
  std::vector<double> v(tree.joints.size(), 0.0);
  for (std::size_t k = 0; k < v.size(); ++k)
    v[k] = std::clamp(0.0, tree.joints[k].lower, tree.joints[k].upper);
  tree.apply_mimics(v);
  return v;
}

// A URDF hand read from its kinematic tree: fingers are the chains from the palm to leaves that a joint moves
// and that collide; each finger's drive, its closing sense, the approach frame and the spread postures
// follow, in that order, each a step of its own.
class HandInference {
 public:
  explicit HandInference(const KinematicTree& tree)
      : tree_(tree), zero_(zero_values(tree)), poses_(tree.link_poses(Pose::Identity(), zero_)) {
    find_chains();
    // The first approach: from the palm towards the fingertips at zero.
    for (const Chain& c : chains_) tips_.push_back(fingertip(tree_, chain_links(c), zero_));
    for (const Vec3& t : tips_) centroid_ += t;
    centroid_ /= double(tips_.size());
    z_ = centroid_.norm() > 1e-9 ? Vec3(centroid_.normalized()) : Vec3::UnitZ();
    find_drives();
    rest_ = zero_;
    oppose();
  }

  json description(const std::string& name) const {
    const json fingers = fingers_json();
    const Approach approach = approach_frame(fingers);
    return {{"name", name},
            {"fingers", fingers},
            {"approach",
             {{"xyz", {approach.origin.x(), approach.origin.y(), approach.origin.z()}},
              {"rpy", {approach.rpy[2], approach.rpy[1], approach.rpy[0]}}}},
            {"postures", postures_json()},
            {"standoffs",
             {0.02 * approach.length, 0.1 * approach.length, 0.25 * approach.length, 0.45 * approach.length,
              0.7 * approach.length}},
            {"pads", true},
            {"fingers_must_touch", false}};
  }

 private:
  struct Approach {
    Vec3 origin, rpy;   // rpy as yaw, pitch, roll
    double length = 0;  // from the palm's face to the farthest reach of the fingers
  };

  bool independent(int k) const {
    return tree_.joints[k].type != JointType::fixed && tree_.joints[k].mimic < 0;
  }

  std::vector<int> chain_links(const Chain& c) const {
    std::vector<int> links;
    for (int k : c.joints) links.push_back(tree_.joints[k].child);
    return links;
  }

  // Chains from the palm to leaves that some joint moves and that have collision geometry.
  void find_chains() {
    std::vector<bool> parent_of(tree_.links.size(), false);
    for (const Joint& j : tree_.joints) parent_of[j.parent] = true;
    for (int l = 1; l < int(tree_.links.size()); ++l) {
      if (parent_of[l]) continue;
      Chain c{l, tree_.chain_to(l)};
      bool moves = false, has_geometry = false;
      for (int k : c.joints) {
        moves = moves || tree_.joints[k].type != JointType::fixed;
        has_geometry = has_geometry || !tree_.links[tree_.joints[k].child].spheres.empty();
      }
      if (moves && has_geometry) chains_.push_back(c);
    }
    if (chains_.empty())
      throw Error("no finger: no chain from the palm to a leaf has a moving joint and collision geometry");
  }

  // A spread: a revolute joint about the approach axis (a Barrett's), or one that joints in other fingers
  // follow while every finger it moves has a bending joint of its own (the Schunk SVH's finger spread, about
  // a tilted axis: the spreads of two other fingers mimic it). A joint that others follow in fingers with no
  // joint of their own closes them together: a parallel gripper's jaw, a linkage's drive.
  bool spreads(int k) const {
    if (tree_.joints[k].type != JointType::revolute) return false;
    if (std::abs(axis_at_zero(k).dot(z_)) > 0.8) return true;
    bool followed_elsewhere = false, moves_any = false;
    for (const Chain& c : chains_) {
      bool has_k = false, has_follower = false, own_joint = false;
      for (int i : c.joints) {
        has_k = has_k || i == k;
        has_follower = has_follower || (i != k && tree_.follows(i, k));
        own_joint = own_joint || (i != k && independent(i));
      }
      if (!has_k && !has_follower) continue;
      if (!own_joint) return false;
      moves_any = true;
      followed_elsewhere = followed_elsewhere || (has_follower && !has_k);
    }
    return moves_any && followed_elsewhere;
  }

  // Joint k's axis in the palm frame, every joint at zero.
  Vec3 axis_at_zero(int k) const {
    const Joint& j = tree_.joints[k];
    return (poses_[j.parent] * j.origin).linear() * j.axis;
  }

  // Whether a later revolute joint of chain c turns about the same axis as joint k (at zero).
  bool flexing(const Chain& c, int k) const {
    if (tree_.joints[k].type != JointType::revolute) return false;
    const Vec3 axis = axis_at_zero(k);
    const auto at = std::find(c.joints.begin(), c.joints.end(), k);
    for (auto i = at; i != c.joints.end(); ++i)
      if (*i != k && tree_.joints[*i].type == JointType::revolute &&
          std::abs(axis_at_zero(*i).dot(axis)) > 0.95)
        return true;
    return false;
  }

  // How much a joint's first motion from zero moves a chain's tip towards or away from the approach axis.
  double axis_rate(const Chain& c, int joint) const {
    const std::vector<int> links = chain_links(c);
    const Joint& j = tree_.joints[joint];
    const double start = std::clamp(0.0, j.lower, j.upper), step = 0.05 * (j.upper - j.lower);
    const auto distance = [&](double value) {
      std::vector<double> v = zero_;
      v[joint] = value;
      tree_.apply_mimics(v);
      const Vec3 off = fingertip(tree_, links, v) - centroid_;
      return (off - off.dot(z_) * z_).norm();
    };
    return std::abs(distance(std::min(start + step, j.upper)) - distance(std::max(start - step, j.lower)));
  }

  // Each independent moving joint is a spread or a bending joint; the first bending joint of a chain drives
  // its finger. A joint that drives several chains (a parallel gripper's jaw with its mimic twin) is one
  // finger.
  void find_drives() {
    for (const Chain& c : chains_) {
      // The drive: the bending joint that moves the tip most towards the axis (a thumb's flexion, not its
      // rotation); bending joints after it close the tip by breakaway, those before it stay at zero.
      // A finger that flexes (a joint whose axis a later joint of the chain shares: knuckles in a row) is
      // driven by a flexing joint; one that turns it sideways (a Shadow hand's abduction) stays at zero.
      bool flexes = false;
      for (int k : c.joints) flexes = flexes || (independent(k) && !spreads(k) && flexing(c, k));
      int drive = -1;
      double fastest = 0;
      for (int k : c.joints) {
        if (!independent(k)) continue;
        if (spreads(k)) {
          if (std::find(spread_joints_.begin(), spread_joints_.end(), k) == spread_joints_.end())
            spread_joints_.push_back(k);
        } else if (!flexes || flexing(c, k)) {
          if (const double rate = axis_rate(c, k); rate > 1.5 * fastest) drive = k, fastest = rate;
        }
      }
      for (int k : c.joints) {
        if (drive < 0 || k <= drive || !independent(k) || spreads(k)) continue;
        auto& later = bending_[drive];
        if (std::find(later.begin(), later.end(), k) == later.end()) later.push_back(k);
      }
      if (drive < 0) drive = followed_drive(c);
      chain_drives_.push_back(drive);
      if (drive >= 0 && std::find(drives_.begin(), drives_.end(), drive) == drives_.end())
        drives_.push_back(drive);
    }
    if (drives_.empty()) throw Error("no finger: no chain from the palm has a joint that bends it");
    std::sort(drives_.begin(), drives_.end());
  }

  struct TipStop {
    Vec3 at, closing;  // the tip, and its unit motion as the drive closes (towards `towards`)
  };
  // Where chain c's tip goes as its drive sweeps its range (five stops), the other joints at `values`.
  std::vector<TipStop> tip_sweep(std::size_t c, std::vector<double> values, const Vec3& towards) const {
    const int d = chain_drives_[c];
    const Joint& j = tree_.joints[d];
    const std::vector<int> links = chain_links(chains_[c]);
    std::vector<Vec3> at;
    for (int i = 0; i <= 4; ++i) {
      values[d] = j.lower + (j.upper - j.lower) * i / 4;
      tree_.apply_mimics(values);
      at.push_back(fingertip(tree_, links, values));
    }
    Vec3 sweep = at.back() - at.front();
    if (sweep.dot(towards - at[2]) < 0) sweep = -sweep;
    std::vector<TipStop> out;
    for (int i = 0; i <= 4; ++i) {
      Vec3 motion = at[std::min(i + 1, 4)] - at[std::max(i - 1, 0)];
      if (motion.dot(sweep) < 0) motion = -motion;
      out.push_back({at[i], motion.norm() > 1e-12 ? Vec3(motion.normalized()) : Vec3::Zero()});
    }
    return out;
  }

  // Opposition: the joints of a chain before its drive (a thumb's rotation and abduction) stay at zero
  // unless other values let its tip, closing, meet another finger's tip closing the opposite way under half
  // as far as it does at zero: the thumb meets the fingertips, as a human thumb does (fingers side by side,
  // closing the same way, do not count). A Shadow hand's thumb lies in the palm's plane at zero, never
  // opposite the fingers. Each chain is searched on a grid of its range, the others at zero.
  void oppose() {
    std::vector<Vec3> tips_at_zero;
    for (const Chain& c : chains_) tips_at_zero.push_back(fingertip(tree_, chain_links(c), zero_));
    for (std::size_t c = 0; c < chains_.size(); ++c) {
      const int drive = chain_drives_[c];
      std::vector<int> before;
      for (int k : chains_[c].joints) {
        if (k == drive) break;
        if (independent(k) && !spreads(k) && tree_.joints[k].type == JointType::revolute) before.push_back(k);
      }
      if (drive < 0 || before.empty() || before.size() > 3) continue;
      std::vector<TipStop> others;
      Vec3 middle = Vec3::Zero();  // of the other fingers' tips
      int fingers = 0;
      for (std::size_t o = 0; o < chains_.size(); ++o)
        if (chain_drives_[o] >= 0 && chain_drives_[o] != drive) {
          middle += tips_at_zero[o], ++fingers;
          for (const TipStop& p : tip_sweep(o, zero_, tips_at_zero[c])) others.push_back(p);
        }
      if (fingers == 0) continue;
      middle /= double(fingers);
      const auto nearest = [&](const std::vector<double>& values) {
        double least = std::numeric_limits<double>::infinity();
        for (const TipStop& p : tip_sweep(c, values, middle))
          for (const TipStop& q : others)
            if (p.closing.dot(q.closing) < -0.3) least = std::min(least, (p.at - q.at).norm());
        return least;
      };
      constexpr int kSteps = 6;  // a grid of 7 values per joint
      double best = 0.5 * nearest(zero_);
      std::vector<double> chosen;
      std::vector<int> step(before.size(), 0);
      for (bool more = true; more;) {
        std::vector<double> values = zero_;
        for (std::size_t i = 0; i < before.size(); ++i) {
          const Joint& j = tree_.joints[before[i]];
          values[before[i]] = j.lower + (j.upper - j.lower) * step[i] / kSteps;
        }
        if (const double d = nearest(values); d < best) {
          best = d, chosen.clear();
          for (int k : before) chosen.push_back(values[k]);
        }
        more = false;
        for (std::size_t i = 0; i < step.size() && !more; ++i)
          if (++step[i] <= kSteps)
            more = true;
          else
            step[i] = 0;
      }
      for (std::size_t i = 0; i < chosen.size(); ++i)
        opposed_[before[i]] = chosen[i], rest_[before[i]] = chosen[i];
    }
    tree_.apply_mimics(rest_);
  }

  // A chain moved only by mimic joints belongs to the finger of the joint they follow (-1: none does).
  int followed_drive(const Chain& c) const {
    int drive = -1;
    for (int k : c.joints)
      if (tree_.joints[k].mimic >= 0) {
        int m = k;
        for (std::size_t s = 0; tree_.joints[m].mimic >= 0 && s <= tree_.joints.size(); ++s)
          m = tree_.joints[m].mimic;
        if (!spreads(m)) drive = m;
      }
    return drive;
  }

  // How far finger f's tip is from the approach axis (a jaw's branches: from each other) with `joint` at
  // `value` and the rest at zero, opposing joints at their values.
  double tip_distance(std::size_t f, const std::vector<int>& finger_links, int joint, double value) const {
    std::vector<double> v = rest_;
    v[joint] = value;
    tree_.apply_mimics(v);
    const std::vector<Pose> p = tree_.link_poses(Pose::Identity(), v);
    // Branches of this finger: its links grouped by the joint that first moves them out of the palm's chain.
    std::map<int, std::vector<int>> branches;
    for (int l : finger_links) {
      const std::vector<int> chain = tree_.chain_to(l);
      int first = -1;
      for (int k : chain)
        if (k == drives_[f] || tree_.follows(k, drives_[f])) {
          first = k;
          break;
        }
      branches[first].push_back(l);
    }
    // The jaws are the two branches whose tips lie farthest apart: a linkage's inner knuckles are branches
    // too (a Robotiq 2F's four-bar, each side two), which close with their side, not towards the other.
    if (branches.size() >= 2) {
      std::vector<Vec3> tips;
      for (const auto& [first, links] : branches) tips.push_back(tip_point(tree_, links, p));
      double widest = 0;
      for (std::size_t a = 0; a < tips.size(); ++a)
        for (std::size_t b = a + 1; b < tips.size(); ++b)
          widest = std::max(widest, (tips[a] - tips[b]).norm());
      return widest;
    }
    const Vec3 off = tip_point(tree_, finger_links, p) - centroid_;
    return (off - off.dot(z_) * z_).norm();
  }

  // The sense of a joint's first motion from its zero (clamped to its range) that brings finger f's tip
  // nearer to the approach axis (a jaw's branches: towards each other).
  int closing_sense(std::size_t f, const std::vector<int>& finger_links, int joint) const {
    const Joint& j = tree_.joints[joint];
    const double start = std::clamp(0.0, j.lower, j.upper), step = 0.05 * (j.upper - j.lower);
    return tip_distance(f, finger_links, joint, std::min(start + step, j.upper)) <
                   tip_distance(f, finger_links, joint, std::max(start - step, j.lower))
               ? 1
               : -1;
  }

  json fingers_json() const {
    json fingers = json::array();
    for (std::size_t f = 0; f < drives_.size(); ++f) {
      const std::vector<int> links = tree_.moved_links(drives_[f]);
      const Joint& d = tree_.joints[drives_[f]];
      json finger = {{"name", d.name}, {"joint", d.name}, {"closing", closing_sense(f, links, drives_[f])}};
      const auto later = bending_.find(drives_[f]);
      if (later != bending_.end() && !later->second.empty()) {
        // The last bending joint keeps closing the tip once the inner links stop (the others stay open).
        finger["breakaway"] = true;
        finger["tip_closing"] = closing_sense(f, links, later->second.back());
      }
      fingers.push_back(finger);
    }
    return fingers;
  }

  // From the palm towards the fingertips half closed (in front of the palm, where they close on an object:
  // along the fingers of a Barrett, obliquely between palm and fingers of a humanlike hand); the frame on the
  // palm's face (the farthest reach of the links no joint moves, along z), x across the first finger (a jaw's
  // branches: between them).
  Approach approach_frame(const json& fingers) const {
    std::vector<double> half = rest_;
    for (const json& finger : fingers) {
      const int k = tree_.joint_index(finger["joint"].get<std::string>());
      half[k] = 0.5 * (tree_.joints[k].lower + tree_.joints[k].upper);
    }
    tree_.apply_mimics(half);
    Vec3 half_centroid = Vec3::Zero();
    for (const Chain& c : chains_)
      half_centroid += fingertip(tree_, chain_links(c), half) / double(chains_.size());
    const Vec3 z = half_centroid.norm() > 1e-9 ? Vec3(half_centroid.normalized()) : z_;
    std::vector<bool> moving(tree_.links.size(), false);
    for (std::size_t k = 0; k < tree_.joints.size(); ++k)
      if (tree_.joints[k].type != JointType::fixed)
        for (int l : tree_.moved_links(int(k))) moving[l] = true;
    double face = 0, reach = 0;
    for (std::size_t l = 0; l < tree_.links.size(); ++l)
      for (const Sphere& s : tree_.links[l].spheres) {
        const double along = (poses_[l] * s.center).dot(z) + s.radius;
        if (!moving[l])
          face = std::max(face, along);
        else
          reach = std::max(reach, along);
      }
    Vec3 x = tips_.front() - tips_.front().dot(z) * z;
    if (tips_.size() >= 2 && drives_.size() == 1) x = tips_[0] - tips_[1], x -= x.dot(z) * z;
    if (!(x.norm() > 1e-9)) x = z.unitOrthogonal();
    x.normalize();
    Eigen::Matrix3d r;
    r << x, z.cross(x), z;
    return {face * z, r.eulerAngles(2, 1, 0), std::max(reach - face, 1e-3)};
  }

  // The spread joints together at fractions of their ranges from the end nearest zero.
  json postures_json() const {
    json postures = json::array();
    const std::vector<double> fractions =
        spread_joints_.empty() ? std::vector<double>{0.0} : std::vector<double>{0.0, 0.5, 1.0};
    for (double t : fractions) {
      json values = json::object();
      for (const auto& [k, value] : opposed_) values[tree_.joints[k].name] = value;
      for (int k : spread_joints_) {
        const Joint& j = tree_.joints[k];
        const double near = std::clamp(0.0, j.lower, j.upper);
        const double far = std::abs(j.upper - near) >= std::abs(j.lower - near) ? j.upper : j.lower;
        values[j.name] = near + t * (far - near);
      }
      postures.push_back(
          {{"name", spread_joints_.empty() ? std::string("open")
                                           : "spread " + std::to_string(int(std::lround(100 * t))) + "%"},
           {"values", values}});
    }
    return postures;
  }

  const KinematicTree& tree_;
  const std::vector<double> zero_;  // every joint at 0 clamped to its range, mimics applied
  std::vector<double> rest_;        // zero_ with the opposing joints at their values
  const std::vector<Pose> poses_;   // the links' poses at zero_
  std::vector<Chain> chains_;
  std::vector<Vec3> tips_;  // of chains_, at zero_
  Vec3 centroid_ = Vec3::Zero(), z_ = Vec3::UnitZ();
  std::vector<int> drives_, spread_joints_;
  std::vector<int> chain_drives_;            // of chains_ (-1: none)
  std::map<int, double> opposed_;            // joint -> the value that opposes its chain to the others
  std::map<int, std::vector<int>> bending_;  // drive -> later bending joints of its chains
};

json infer_hand(const KinematicTree& tree, const std::string& name) {
  return HandInference(tree).description(name);
}

// A sidecar's "couplings": {"joint": {"joint": master, "multiplier": m, "offset": o}} added as mimics.
void apply_couplings(const json& couplings, KinematicTree& tree, const std::string& where) {
  if (!couplings.is_object())
    throw Error(where + ": couplings must map joint names to {joint, multiplier, offset}");
  for (auto it = couplings.begin(); it != couplings.end(); ++it) {
    const int k = tree.joint_index(it.key());
    const std::string what = where + ": couplings." + it.key();
    if (k < 0) throw Error(what + ": no such joint");
    const int m = tree.joint_index(detail::text(detail::member(it.value(), "joint", what), what + ".joint"));
    if (m < 0 || m == k || tree.joints[m].type == JointType::fixed || tree.joints[k].type == JointType::fixed)
      throw Error(what + ": must couple a moving joint to another moving joint");
    tree.joints[k].mimic = m;
    tree.joints[k].multiplier = detail::number(it.value(), "multiplier", 1.0, what);
    tree.joints[k].offset = detail::number(it.value(), "offset", 0.0, what);
  }
  if (const int k = tree.mimic_cycle(); k >= 0)
    throw Error(where + ": the couplings of " + tree.joints[k].name + " form a cycle");
}

double hand_size(const ImportedTree& t) {
  Eigen::AlignedBox3d box;
  const std::vector<Pose> poses = t.tree.link_poses(Pose::Identity(), zero_values(t.tree));
  for (std::size_t l = 0; l < t.shapes.size(); ++l)
    for (const Vec3& v : t.shapes[l].collision.vertices) box.extend(poses[l] * v);
  return box.isEmpty() ? 0.0 : box.sizes().norm();
}

// Runs `load` with every error about the URDF or its sidecar naming the file it is about (once).
template <typename Load>
auto naming_the_file(const std::string& file, const std::string& sidecar, Load&& load) {
  try {
    return load();
  } catch (const json::exception& e) {
    throw Error((sidecar.empty() ? file : sidecar) + ": not a valid URDF sidecar (" + e.what() + ")");
  } catch (const Error& e) {
    const std::string message = e.what();
    if (message.rfind(file, 0) == 0 || (!sidecar.empty() && message.rfind(sidecar, 0) == 0)) throw;
    throw Error(file + ": " + message);
  }
}

}  // namespace

bool is_urdf(const std::string& spec) {
  const fs::path file = split_spec(spec).file;
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".urdf";
}

HandModel load_urdf_hand(const std::string& spec, const HandOptions& options) {
  const UrdfSpec s = split_spec(spec);
  const std::string file = s.file.string();
  if (options.scale != 1.0) throw Error(file + ": a URDF hand has its own size (no scale)");
  const urdf::ModelInterfaceSharedPtr model = parse_file(s.file);
  std::string sidecar_file;
  const json sidecar = read_sidecar(s.file, options.config, sidecar_file);
  const std::string where = sidecar_file.empty() ? file : sidecar_file;
  return naming_the_file(file, sidecar_file, [&] {
    GeometryReader reader(s.file.parent_path(), options.package_paths, file);
    // A palm named by the sidecar or the spec is the hand (what is above it, an arm, is not); else inferred.
    const std::string named =
        sidecar.contains("palm") ? detail::text(sidecar["palm"], where + ": palm") : s.link;
    const urdf::Link* inferred = named.empty() ? &inferred_palm(*model) : nullptr;
    ImportedTree t = import_tree(*model, inferred ? inferred->name : named, reader, nullptr, file);
    if (inferred) attach_ancestors(*inferred, reader, t, file);
    if (sidecar.contains("couplings")) apply_couplings(sidecar["couplings"], t.tree, where);

    // Proxies: fingers finer than the palm (their faces make the contacts).
    const double size = hand_size(t);
    if (!(size > 0)) throw Error(file + ": the hand has no collision geometry");
    const double finger_cell = std::clamp(size / 100, 1e-3, 5e-3), palm_cell = 2.5 * finger_cell;
    std::vector<bool> moving(t.tree.links.size(), false);
    for (std::size_t k = 0; k < t.tree.joints.size(); ++k)
      if (t.tree.joints[k].type != JointType::fixed)
        for (int l : t.tree.moved_links(int(k))) moving[l] = true;
    for (std::size_t l = 0; l < t.tree.links.size(); ++l) {
      Link& link = t.tree.links[l];
      link.mesh = t.shapes[l].visual;
      // Visual and collision geometry both: a scene shows the visual one, and nothing shown may enter the
      // object.
      if (!t.shapes[l].collision.empty())
        cover_with_cells(link, {&t.shapes[l].collision, &t.shapes[l].visual},
                         moving[l] ? finger_cell : palm_cell);
    }

    json description =
        infer_hand(t.tree, model->getName().empty() ? s.file.stem().string() : model->getName());
    for (auto it = sidecar.begin(); it != sidecar.end(); ++it)
      if (it.key() != "palm" && it.key() != "couplings") description[it.key()] = it.value();
    HandModel hand = detail::hand_from_description(description, std::move(t.tree), 1.0, where);
    hand.source = spec;
    hand.sidecar = sidecar_file;
    hand.warnings = t.warnings;
    return hand;
  });
}

RobotModel load_urdf_robot(const std::string& spec, const RobotOptions& options) {
  const UrdfSpec s = split_spec(spec);
  const std::string file = s.file.string();
  if (options.height != 0) throw Error(file + ": a URDF robot does not scale with a body height");
  const urdf::ModelInterfaceSharedPtr model = parse_file(s.file);
  std::string sidecar_file;
  const json sidecar = read_sidecar(s.file, "", sidecar_file);
  const std::string where = sidecar_file.empty() ? file : sidecar_file;
  return naming_the_file(file, sidecar_file, [&] {
    const urdf::LinkConstSharedPtr root = s.link.empty() ? model->getRoot() : model->getLink(s.link);
    if (!root) throw Error(file + ": no link named " + s.link);
    // The flange: the sidecar's, or the last link of the longest chain (joints counted; fewer moving ones
    // win).
    std::string flange;
    if (sidecar.contains("flange")) {
      flange = detail::text(sidecar["flange"], where + ": flange");
    } else {
      std::size_t best_joints = 0, best_moving = 0;
      std::vector<std::pair<urdf::LinkConstSharedPtr, std::pair<std::size_t, std::size_t>>> stack{
          {root, {0, 0}}};
      while (!stack.empty()) {
        const auto [link, counts] = stack.back();
        stack.pop_back();
        if (link->child_links.empty()) {
          const bool better = counts.first > best_joints ||
                              (counts.first == best_joints && counts.second < best_moving) ||
                              (counts.first == best_joints && counts.second == best_moving &&
                               (flange.empty() || link->name < flange));
          if (better) flange = link->name, best_joints = counts.first, best_moving = counts.second;
        }
        for (const auto& child : link->child_links) {
          const auto joint = child->parent_joint;
          const bool moves = joint && joint->type != urdf::Joint::FIXED;
          stack.push_back({child, {counts.first + 1, counts.second + (moves ? 1 : 0)}});
        }
      }
    }
    std::set<std::string> chain_links;
    urdf::LinkConstSharedPtr at = model->getLink(flange);
    if (!at) throw Error(where + ": the flange " + flange + " is not a link");
    for (; at && at != root; at = at->getParent()) chain_links.insert(at->name);
    if (!at) throw Error(where + ": the flange " + flange + " is not below " + root->name);

    GeometryReader reader(s.file.parent_path(), options.package_paths, file);
    ImportedTree t = import_tree(*model, root->name, reader, &chain_links, file);
    for (std::size_t l = 0; l < t.tree.links.size(); ++l) {
      Link& link = t.tree.links[l];
      link.mesh = t.shapes[l].visual;
      // One capsule holding the link's collision geometry: an arm link is one elongated body.
      if (!t.shapes[l].collision.empty())
        link.capsules.push_back(enclosing_capsule(t.shapes[l].collision.vertices));
      cover_with_spheres(link);
    }
    RobotModel robot;
    robot.name = model->getName();
    robot.arm = std::move(t.tree);
    robot.flange = robot.arm.link_index(flange);
    json description = sidecar;
    description["rest_optional"] = true;
    detail::complete_robot(robot, description, options, 1.0, where);
    return robot;
  });
}

}  // namespace graspkit::grasp
