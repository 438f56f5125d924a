#include "grasp_physics.h"

#include "../common/error.h"
#include "../common/parallel_for.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <map>

namespace graspkit::physics {

namespace {

constexpr double kGravity = 9.81;

// MuJoCo reports errors through a handler that, left alone, prints and exits the process; warnings it also
// counts in mjData, which is where the protocol reads them.
void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = [](const char* message) { throw Error(std::string("MuJoCo: ") + message); };
    mju_user_warning = [](const char*) {};
  });
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// The scene compiled from memory. MuJoCo's XML parser keeps global state: one load at a time.
ModelPtr compile(const std::string& xml) {
  install_handlers();
  static std::mutex loading;
  const std::lock_guard<std::mutex> lock(loading);
  auto vfs = std::make_unique<mjVFS>();  // 2 MB of file names: not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), "scene.xml", int(xml.size())) != 0)
    throw Error("MuJoCo: no room for the scene");
  const int file = mj_findFileVFS(vfs.get(), "scene.xml");
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML("scene.xml", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw Error(std::string("MuJoCo refused the scene: ") + error);
  return ModelPtr(m);
}

// Steps for `seconds` (their number rounded, as the replaying scripts do); false when the simulation
// diverged. A trial whose object has left by more than `gone` (five times the threshold: it does not come
// back) stops there.
bool advance(const mjModel* m, mjData* d, double seconds, int object = -1,
             const Eigen::Vector3d& from = Eigen::Vector3d::Zero(), double gone = 0) {
  const long steps = std::lround(seconds / m->opt.timestep);
  for (long i = 0; i < steps; ++i) {
    mj_step(m, d);
    if (object >= 0 && i % 50 == 49 && (Eigen::Vector3d(d->xpos + 3 * object) - from).norm() > gone) break;
  }
  return d->warning[mjWARN_BADQACC].number == 0 && d->warning[mjWARN_CONTACTFULL].number == 0 &&
         d->warning[mjWARN_CNSTRFULL].number == 0;
}

int id(const mjModel* m, mjtObj type, const char* name) {
  const int i = mj_name2id(m, type, name);
  if (i < 0) throw Error(std::string("the scene has no ") + name);
  return i;
}

}  // namespace

std::string engine_version() {
  const int v = mj_version();  // 222 for 2.2.2
  return "mujoco " + std::to_string(v / 100) + "." + std::to_string(v / 10 % 10) + "." +
         std::to_string(v % 10);
}

PhysicsVerdict run_protocol(const Scene& scene, const PhysicsOptions& options, bool release,
                            ParallelFor* pool) {
  const ModelPtr model = compile(scene.xml);
  const mjModel* m = model.get();
  const int object = id(m, mjOBJ_BODY, "object");
  const DataPtr squeezed(mj_makeData(m));
  mjData* d = squeezed.get();
  mj_resetDataKeyframe(m, d, id(m, mjOBJ_KEY, "grasp"));
  mj_forward(m, d);
  const Eigen::Vector3d x0(d->xpos + 3 * object);
  const Eigen::Quaterniond q0(d->xquat[4 * object], d->xquat[4 * object + 1], d->xquat[4 * object + 2],
                              d->xquat[4 * object + 3]);
  const double weight = m->body_mass[object] * kGravity;

  PhysicsVerdict out;
  out.stable = advance(m, d, options.squeeze_time);
  if (release) {
    const int key = id(m, mjOBJ_KEY, "release");
    for (int k = 0; k < m->nu; ++k) d->ctrl[k] = m->key_ctrl[key * m->nu + k];
    d->xfrc_applied[6 * object + 2] = -weight;
    out.stable = advance(m, d, options.release_time) && out.stable;
    d->xfrc_applied[6 * object + 2] = 0;
  }
  for (int c = 0; c < d->ncon; ++c)
    out.contacts_after_squeeze +=
        (m->geom_bodyid[d->contact[c].geom1] == object) != (m->geom_bodyid[d->contact[c].geom2] == object);

  const Eigen::Vector3d directions[6] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                         Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY(),
                                         Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
  out.trials.resize(6);
  std::vector<char> stable(6, 1);
  const auto trial = [&](std::size_t i, int) {
    // The squeezed state as the replaying scripts restore it: positions, velocities, activations, controls,
    // the solver's warm start and the time (a copy of all of mjData gave results that changed with the
    // thread).
    const DataPtr own(mj_makeData(m));
    mjData* t = own.get();
    mju_copy(t->qpos, d->qpos, m->nq);
    mju_copy(t->qvel, d->qvel, m->nv);
    mju_copy(t->act, d->act, m->na);
    mju_copy(t->ctrl, d->ctrl, m->nu);
    mju_copy(t->qacc_warmstart, d->qacc_warmstart, m->nv);
    t->time = d->time;
    for (int k = 0; k < 3; ++k) t->xfrc_applied[6 * object + k] = weight * directions[i][k];
    mj_forward(m, t);
    stable[i] = advance(m, t, options.load_time, object, x0, 5 * options.max_displacement);
    Trial& r = out.trials[i];
    r.direction = directions[i];
    r.displacement = (Eigen::Vector3d(t->xpos + 3 * object) - x0).norm();
    const Eigen::Quaterniond q(t->xquat[4 * object], t->xquat[4 * object + 1], t->xquat[4 * object + 2],
                               t->xquat[4 * object + 3]);
    r.rotation = 2 * std::acos(std::min(1.0, std::abs(q.dot(q0)))) * 180 / M_PI;
    r.held = r.displacement <= options.max_displacement && r.rotation <= options.max_rotation;
  };
  if (pool)
    pool->run(6, trial);
  else
    for (std::size_t i = 0; i < 6; ++i) trial(i, 0);
  for (std::size_t i = 0; i < 6; ++i) out.stable = out.stable && stable[i];
  out.held = out.stable;
  for (Trial& t : out.trials) {
    if (!out.stable) t.held = false;
    out.held = out.held && t.held;
  }
  return out;
}

struct GraspPhysics::Cache {
  std::mutex mutex;
  std::map<std::string, PhysicsVerdict> verdicts;  // by the bytes of the palm pose and the joints
};

GraspPhysics::GraspPhysics(const grasp::HandModel& hand, ObjectBody object, PhysicsOptions options,
                           bool soft_contacts)
    : hand_(hand),
      object_(std::move(object)),
      options_(options),
      soft_(soft_contacts),
      cache_(std::make_unique<Cache>()) {}

GraspPhysics::~GraspPhysics() = default;

Scene GraspPhysics::scene(const grasp::PlannedGrasp& grasp) const {
  PlacedHand placed{&hand_, grasp.hand_pose, grasp.joints, grasp.posture, soft_, ""};
  return physics_scene(object_, {placed}, options_);
}

PhysicsVerdict GraspPhysics::test(const grasp::PlannedGrasp& grasp, ParallelFor* pool) const {
  std::string key(reinterpret_cast<const char*>(grasp.hand_pose.matrix().data()), 16 * sizeof(double));
  key.append(reinterpret_cast<const char*>(grasp.joints.data()), grasp.joints.size() * sizeof(double));
  {
    const std::lock_guard<std::mutex> lock(cache_->mutex);
    const auto found = cache_->verdicts.find(key);
    if (found != cache_->verdicts.end()) return found->second;
  }
  PhysicsVerdict verdict = run_protocol(scene(grasp), options_, false, pool);
  const std::lock_guard<std::mutex> lock(cache_->mutex);
  return cache_->verdicts.emplace(std::move(key), std::move(verdict)).first->second;
}

}  // namespace graspkit::physics
